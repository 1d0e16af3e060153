# Benchmarks print figures; they are not timed tests. CTest runs a quick pass only to
# keep them from rotting; run build/tests/bench/accelcal-bench for the real figures.
add_executable(accelcal-bench bench_core.cpp)
target_link_libraries(accelcal-bench PRIVATE accelcal::core)
target_compile_definitions(accelcal-bench PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(accelcal-bench accelcal-cli)
add_test(NAME bench_smoke COMMAND accelcal-bench --quick --work ${CMAKE_CURRENT_BINARY_DIR}/bench-smoke)
