# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(accelcal main.cpp)
target_link_libraries(accelcal PRIVATE accelcal::ui)
# The window icon, built into the program (the drawn 256 px icon).
set_source_files_properties(${ACCELCAL_WINDOW_ICON} PROPERTIES GENERATED TRUE QT_RESOURCE_ALIAS accelcal.png)
qt_add_resources(accelcal icon PREFIX / BASE ${CMAKE_BINARY_DIR} FILES ${ACCELCAL_WINDOW_ICON})
add_dependencies(accelcal icons)
install(TARGETS accelcal RUNTIME DESTINATION bin COMPONENT desktop)
