# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: Qt-free, so the command line runs on any cluster node. A shared library
# (libaccelcal.so.MAJOR.MINOR) that other programs link through find_package(accelcal)
# (docs/library.md); its solver, readers' and compression libraries stay private, so a
# program that uses it needs only the library and nlohmann_json's headers.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat REQUIRED)
# Debian's libzip CMake config demands the zipcmp tools; find the library directly.
find_path(LIBZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(LIBZIP_LIBRARY zip REQUIRED)
# libdeflate: the gzip the exports write (output_file.cpp), several times zlib's speed.
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(LIBDEFLATE_LIBRARY deflate REQUIRED)
# HDF5's C library (the serial build, the one Debian's VTK links): the .h5 export.
find_package(HDF5 REQUIRED COMPONENTS C)

configure_file(include/accelcal/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/accelcal/version.h)

add_library(accelcal_core SHARED
    src/error.cpp
    src/recording.cpp
    src/coefficients.cpp
    src/datetime.cpp
    src/output_file.cpp
    src/input_identity.cpp
    src/personal_metadata.cpp
    src/option_table.cpp
    src/read_option_text.cpp
    src/export/corrected_export.cpp
    src/export/cwa_writer.cpp
    src/export/sample_csv_writer.cpp
    src/export/sample_npy_writer.cpp
    src/export/sample_hdf5_writer.cpp
    src/features.cpp
    src/stillness.cpp
    src/exclusions.cpp
    src/gates.cpp
    src/findings.cpp
    src/identifiability.cpp
    src/calibration.cpp
    src/calibration_state.cpp
    src/fit/closest_point_iteration.cpp
    src/fit/robust_fit.cpp
    src/pipeline.cpp
    src/sample_column.cpp
    src/temperature_column.cpp
    src/sample_store.cpp
    src/overview.cpp
    src/load_preview.cpp
    src/loaded_recording.cpp
    src/memory_budget.cpp
    src/result_json.cpp
    src/coefficient_files.cpp
    src/coefficient_choice.cpp
    src/study.cpp
    src/study_folder.cpp
    src/coefficient_forms.cpp
    src/still_point_tables.cpp
    src/text/byte_source.cpp
    src/text/csv_fields.cpp
    src/text/utf8.cpp
    src/readers/csv_dialect.cpp
    src/readers/csv_reader.cpp
    src/readers/formats.cpp
    src/readers/block_sequencer.cpp
    src/readers/cwa_reader.cpp
    src/readers/geneactiv_reader.cpp
    src/readers/gt3x_reader.cpp
    src/readers/actilife_csv.cpp
    src/readers/geneactiv_csv.cpp
    src/readers/read_ahead.cpp
    src/text/line_source.cpp
    src/simulate/simulated_recording.cpp
    src/simulate/simulated_file.cpp
)
add_library(accelcal::core ALIAS accelcal_core)
# Before 1.0 every minor version may change the C++ ABI: it is in the soname.
set_target_properties(accelcal_core PROPERTIES
    OUTPUT_NAME accelcal EXPORT_NAME core
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(accelcal_core
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE src ${LIBZIP_INCLUDE_DIR} ${LIBDEFLATE_INCLUDE_DIR})
find_package(Threads REQUIRED)  # readers decode ahead on a thread of their own
target_link_libraries(accelcal_core
    PUBLIC nlohmann_json::nlohmann_json
    PRIVATE Threads::Threads Ceres::ceres Eigen3::Eigen ZLIB::ZLIB FastFloat::fast_float ${LIBZIP_LIBRARY}
            ${LIBDEFLATE_LIBRARY} HDF5::HDF5)
# Coverage for libFuzzer in the code it explores (the readers live here).
if(ACCELCAL_FUZZ)
    target_compile_options(accelcal_core PRIVATE -fsanitize=fuzzer-no-link)
endif()
# Lets the feature pass vectorise its sums without -ffast-math: the extremes by OpenMP's
# simd reductions (exact in any order), the sums in lanes of their own; std::sqrt need not
# set errno (nothing reads it), so it stays an instruction instead of a call.
set_source_files_properties(src/features.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno")

# The project's own programs and tests may also use the helpers in src/ (text/csv_fields.h
# ...), which are not installed.
add_library(accelcal_core_internal INTERFACE)
add_library(accelcal::core_internal ALIAS accelcal_core_internal)
target_include_directories(accelcal_core_internal INTERFACE src)
target_link_libraries(accelcal_core_internal INTERFACE accelcal_core)

# Installed: the library (package libaccelcal), and for programs built against it
# (package accelcal-dev) the public headers, the soname link and the CMake package.
set(ACCELCAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/accelcal)
install(TARGETS accelcal_core EXPORT accelcal-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library NAMELINK_COMPONENT development)
install(DIRECTORY include/accelcal ${CMAKE_CURRENT_BINARY_DIR}/include/accelcal
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development FILES_MATCHING PATTERN "*.h")
install(EXPORT accelcal-targets NAMESPACE accelcal:: DESTINATION ${ACCELCAL_CMAKE_DIR} COMPONENT development)
configure_package_config_file(accelcal-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/accelcal-config.cmake
                              INSTALL_DESTINATION ${ACCELCAL_CMAKE_DIR})
# Same minor version only: the ABI changes between them before 1.0.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/accelcal-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/accelcal-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/accelcal-config-version.cmake
        DESTINATION ${ACCELCAL_CMAKE_DIR} COMPONENT development)
