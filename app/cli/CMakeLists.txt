# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(accelcal-cli
    main.cpp
    arguments.cpp
    progress_line.cpp
    calibrate_command.cpp
    inputs.cpp
    batch.cpp
    simulate_command.cpp
    summarize_command.cpp
    report_loader.cpp
)
# No Qt, VTK or EGL (a test checks with ldd): --report loads the report plugin.
target_link_libraries(accelcal-cli PRIVATE accelcal::core_internal accelcal_report_plugin_contract ${CMAKE_DL_LIBS})
# Built with it, so that --report works in the build tree too.
add_dependencies(accelcal-cli accelcal_report_plugin)
install(TARGETS accelcal-cli RUNTIME DESTINATION bin COMPONENT cli)
