# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets, one per reader and one for format detection (fuzz_reader.cpp).
# With ACCELCAL_FUZZ (clang), they are libFuzzer programs and CTest fuzzes each for
# ACCELCAL_FUZZ_SECONDS from seeds cut from ../shared/data; in any build they also
# replay the inputs kept in regressions/ (every bug fuzzing found) and the seeds.
find_path(LIBZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(LIBZIP_LIBRARY zip REQUIRED)

add_executable(accelcal-fuzz-seeds make_seeds.cpp)
target_include_directories(accelcal-fuzz-seeds PRIVATE ${LIBZIP_INCLUDE_DIR})
target_link_libraries(accelcal-fuzz-seeds PRIVATE ${LIBZIP_LIBRARY})

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seeds COMMAND accelcal-fuzz-seeds ${ACCELCAL_SHARED_DIR} ${seeds})
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)

set(ACCELCAL_FUZZ_SECONDS 30 CACHE STRING "How long CTest fuzzes each target")

foreach(format csv cwa bin gt3x actilife detect)
    set(target fuzz_${format})
    set(kept ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${format})
    if(ACCELCAL_FUZZ)
        add_executable(${target} fuzz_reader.cpp)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(${target} fuzz_reader.cpp replay_main.cpp)
    endif()
    target_compile_definitions(${target} PRIVATE ACCELCAL_FUZZ_FORMAT="${format}")
    # The readers' own headers: a fuzz target calls one reader, not the detection.
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/tests/support)
    target_link_libraries(${target} PRIVATE accelcal::core)

    # Every build: the kept inputs and the seeds, each read once. libFuzzer (-runs=0:
    # run the folders given, and stop) adds to the first folder it is given, so that is
    # a scratch folder here, never the source tree.
    if(ACCELCAL_FUZZ)
        set(scratch ${CMAKE_CURRENT_BINARY_DIR}/replayed/${format})
        file(MAKE_DIRECTORY ${scratch})
        add_test(NAME ${target}_replay COMMAND ${target} ${scratch} ${kept} ${seeds}/${format} -runs=0)
    else()
        add_test(NAME ${target}_replay COMMAND ${target} ${kept} ${seeds}/${format})
    endif()
    set_tests_properties(${target}_replay PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
    if(ACCELCAL_FUZZ)
        add_test(NAME ${target} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}>
                 ${format} ${ACCELCAL_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR})
        set_tests_properties(${target} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)
    endif()
endforeach()
