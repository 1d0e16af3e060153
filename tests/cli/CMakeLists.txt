# SPDX-License-Identifier: GPL-3.0-or-later
set(CMAKE_AUTOMOC ON)
foreach(name test_cli test_batch test_output_faults test_refused_never_applied)
    accelcal_add_test(${name} SOURCES ${name}.cpp LIBS nlohmann_json::nlohmann_json Qt6::Gui)
    target_compile_definitions(${name} PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
    add_dependencies(${name} accelcal-cli)
endforeach()

accelcal_add_test(test_limits SOURCES test_limits.cpp LIBS nlohmann_json::nlohmann_json accelcal_device_writers)
target_compile_definitions(test_limits PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(test_limits accelcal-cli)
set_tests_properties(test_limits PROPERTIES TIMEOUT 600)

accelcal_add_test(test_study_folder SOURCES test_study_folder.cpp LIBS nlohmann_json::nlohmann_json accelcal_device_writers)
target_compile_definitions(test_study_folder PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(test_study_folder accelcal-cli)
set_tests_properties(test_study_folder PROPERTIES TIMEOUT 600)

# The command line links no desktop stack; --report goes through the plugin.
add_test(NAME cli_without_desktop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_without_desktop.sh $<TARGET_FILE:accelcal-cli>
                 $<TARGET_FILE:accelcal_report_plugin> $<TARGET_FILE:accelcal_core>)
