set(CMAKE_AUTOMOC ON)
accelcal_add_test(test_main_window SOURCES test_main_window.cpp LIBS accelcal::ui accelcal_device_writers)
accelcal_add_test(test_calibration_gui SOURCES test_calibration_gui.cpp LIBS accelcal::ui accelcal_device_writers)
