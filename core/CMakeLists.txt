# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: Qt-free, so the command line runs on any cluster node.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat REQUIRED)
# Debian's libzip CMake config demands the zipcmp tools; find the library directly.
find_path(LIBZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(LIBZIP_LIBRARY zip REQUIRED)

configure_file(include/accelcal/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/accelcal/version.h)

add_library(accelcal_core STATIC
    src/error.cpp
    src/recording.cpp
    src/coefficients.cpp
    src/datetime.cpp
    src/output_file.cpp
    src/input_identity.cpp
    src/personal_metadata.cpp
    src/option_table.cpp
    src/export/sample_csv_writer.cpp
    src/features.cpp
    src/stillness.cpp
    src/exclusions.cpp
    src/gates.cpp
    src/findings.cpp
    src/identifiability.cpp
    src/calibration.cpp
    src/fit/closest_point_iteration.cpp
    src/fit/robust_fit.cpp
    src/pipeline.cpp
    src/sample_store.cpp
    src/overview.cpp
    src/loaded_recording.cpp
    src/memory_budget.cpp
    src/result_json.cpp
    src/coefficient_files.cpp
    src/coefficient_choice.cpp
    src/coefficient_forms.cpp
    src/still_point_tables.cpp
    src/text/byte_source.cpp
    src/text/utf8.cpp
    src/readers/csv_dialect.cpp
    src/readers/csv_reader.cpp
    src/readers/detect.cpp
    src/readers/block_sequencer.cpp
    src/readers/cwa_reader.cpp
    src/readers/geneactiv_reader.cpp
    src/readers/gt3x_reader.cpp
    src/readers/actilife_csv.cpp
    src/text/line_source.cpp
    src/simulate/simulated_recording.cpp
    src/simulate/simulated_csv.cpp
)
add_library(accelcal::core ALIAS accelcal_core)
target_include_directories(accelcal_core
    PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/include
    PRIVATE src ${LIBZIP_INCLUDE_DIR})
target_link_libraries(accelcal_core
    PUBLIC nlohmann_json::nlohmann_json
    PRIVATE Ceres::ceres Eigen3::Eigen ZLIB::ZLIB FastFloat::fast_float ${LIBZIP_LIBRARY})
# Coverage for libFuzzer in the code it explores (the readers live here).
if(ACCELCAL_FUZZ)
    target_compile_options(accelcal_core PRIVATE -fsanitize=fuzzer-no-link)
endif()
# Lets the feature pass vectorise its sums without -ffast-math.
set_source_files_properties(src/features.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
