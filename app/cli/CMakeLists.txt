# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(accelcal-cli
    main.cpp
    arguments.cpp
    progress_line.cpp
    calibrate_command.cpp
    inputs.cpp
    batch.cpp
    out_folder.cpp
    simulate_command.cpp
    summarize_command.cpp
)
target_link_libraries(accelcal-cli PRIVATE accelcal::core accelcal::report)
install(TARGETS accelcal-cli RUNTIME DESTINATION bin)
