# SPDX-License-Identifier: GPL-3.0-or-later
set(CMAKE_AUTOMOC ON)
accelcal_add_test(test_main_window SOURCES test_main_window.cpp LIBS accelcal::ui accelcal_device_writers)
accelcal_add_test(test_calibration_gui SOURCES test_calibration_gui.cpp LIBS accelcal::ui accelcal_device_writers)
target_compile_definitions(test_calibration_gui PRIVATE ACCELCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           ACCELCAL_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
accelcal_add_test(test_real_files SOURCES test_real_files.cpp LIBS accelcal::ui accelcal_device_writers)
accelcal_add_test(test_report SOURCES test_report.cpp LIBS accelcal::report nlohmann_json::nlohmann_json)
target_compile_definitions(test_report PRIVATE ACCELCAL_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
accelcal_add_test(test_study_view SOURCES test_study_view.cpp LIBS accelcal::ui accelcal_device_writers nlohmann_json::nlohmann_json)
target_include_directories(test_study_view PRIVATE ${CMAKE_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_study_view PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(test_study_view accelcal-cli)
