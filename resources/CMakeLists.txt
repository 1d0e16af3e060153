# SPDX-License-Identifier: GPL-3.0-or-later
# The bundled sample recording is made, not stored: this recipe simulates it with the
# command line (two days at 30 Hz with the default miscalibration and temperature drift).
set(ACCELCAL_SAMPLE_ARGS --days 2 --rate 30 --seed 20261214 --quiet)
set(ACCELCAL_SAMPLE ${CMAKE_BINARY_DIR}/sample/accelcal-sample.csv)
add_custom_command(
    OUTPUT ${ACCELCAL_SAMPLE}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/sample
    COMMAND accelcal-cli simulate ${ACCELCAL_SAMPLE_ARGS} ${ACCELCAL_SAMPLE}
    DEPENDS accelcal-cli ${CMAKE_CURRENT_LIST_FILE}
    COMMENT "Simulating the sample recording")
add_custom_target(sample DEPENDS ${ACCELCAL_SAMPLE})

# The icon, drawn at build time at the sizes the desktop's icon theme wants.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
add_executable(accelcal-make-icon icon/make_icon.cpp)
target_link_libraries(accelcal-make-icon PRIVATE Qt6::Gui)
set(ACCELCAL_ICON_SIZES 48 64 128 256)
set(ACCELCAL_ICONS)
foreach(size ${ACCELCAL_ICON_SIZES})
    set(icon ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/accelcal.png)
    add_custom_command(OUTPUT ${icon}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}
        COMMAND accelcal-make-icon ${size} ${icon}
        DEPENDS accelcal-make-icon
        COMMENT "Drawing the ${size} px icon")
    list(APPEND ACCELCAL_ICONS ${icon})
    install(FILES ${icon} DESTINATION share/icons/hicolor/${size}x${size}/apps COMPONENT desktop)
endforeach()
add_custom_target(icons ALL DEPENDS ${ACCELCAL_ICONS})
set(ACCELCAL_WINDOW_ICON ${CMAKE_CURRENT_BINARY_DIR}/icons/256/accelcal.png CACHE INTERNAL "")
