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
