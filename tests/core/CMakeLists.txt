set(CMAKE_AUTOMOC ON)
accelcal_add_test(test_ggir_golden SOURCES test_ggir_golden.cpp)
