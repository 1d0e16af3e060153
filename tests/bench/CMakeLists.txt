# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks print figures; they are not timed tests. CTest runs a quick pass only to
# keep them from rotting; run build/tests/bench/accelcal-bench for the real figures.
add_executable(accelcal-bench bench_core.cpp)
target_link_libraries(accelcal-bench PRIVATE accelcal::core)
target_compile_definitions(accelcal-bench PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(accelcal-bench accelcal-cli)
add_test(NAME bench_smoke COMMAND accelcal-bench --quick --work ${CMAKE_CURRENT_BINARY_DIR}/bench-smoke)

add_executable(accelcal-bench-readers bench_readers.cpp)
target_link_libraries(accelcal-bench-readers PRIVATE accelcal::core accelcal_device_writers)
target_compile_definitions(accelcal-bench-readers PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(accelcal-bench-readers accelcal-cli)
add_test(NAME bench_readers_smoke COMMAND accelcal-bench-readers --quick --work ${CMAKE_CURRENT_BINARY_DIR}/bench-readers-smoke)

add_executable(accelcal-bench-gui bench_gui.cpp)
target_link_libraries(accelcal-bench-gui PRIVATE accelcal::ui accelcal_device_writers)
add_test(NAME bench_gui_smoke COMMAND accelcal-bench-gui --quick --work ${CMAKE_CURRENT_BINARY_DIR}/bench-gui-smoke)
set_tests_properties(bench_gui_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_executable(accelcal-bench-study bench_study.cpp)
target_link_libraries(accelcal-bench-study PRIVATE accelcal::ui nlohmann_json::nlohmann_json)
add_test(NAME bench_study_smoke COMMAND accelcal-bench-study --quick --work ${CMAKE_CURRENT_BINARY_DIR}/bench-study-smoke)
set_tests_properties(bench_study_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_executable(accelcal-bench-identifiability bench_identifiability.cpp)
target_link_libraries(accelcal-bench-identifiability PRIVATE accelcal::core accelcal_posture_study)
add_test(NAME bench_identifiability_smoke COMMAND accelcal-bench-identifiability --quick)

# The Python module's cost per file against accelcal-cli (tests/bench/bench_python.py).
if(TARGET accelcal_python)
    add_test(NAME bench_python_smoke
             COMMAND ${ACCELCAL_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py $<TARGET_FILE:accelcal-cli> --quick)
    set_tests_properties(bench_python_smoke PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/bindings/python")
endif()
