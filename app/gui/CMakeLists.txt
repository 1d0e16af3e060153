add_executable(accelcal main.cpp)
target_link_libraries(accelcal PRIVATE accelcal::ui)
install(TARGETS accelcal RUNTIME DESTINATION bin)
