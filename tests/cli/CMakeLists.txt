set(CMAKE_AUTOMOC ON)
accelcal_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE ACCELCAL_CLI="$<TARGET_FILE:accelcal-cli>")
add_dependencies(test_cli accelcal-cli)
