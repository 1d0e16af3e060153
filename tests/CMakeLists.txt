# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One Qt Test executable per test file, run by CTest.
function(accelcal_add_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBS;ENV" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE accelcal::core_internal accelcal_test_support Qt6::Test ${T_LIBS})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ACCELCAL_SHARED_DIR=${ACCELCAL_SHARED_DIR};${T_ENV}")
endfunction()

add_library(accelcal_test_support STATIC support/test_support.cpp)
target_include_directories(accelcal_test_support PUBLIC support)
target_link_libraries(accelcal_test_support PUBLIC accelcal::core Qt6::Core Qt6::Test)

# Device-format writers (simulated recordings as .cwa, .bin, .gt3x): tests and benchmarks.
add_library(accelcal_device_writers STATIC support/device_writers.cpp)
target_include_directories(accelcal_device_writers PUBLIC support PRIVATE ${LIBZIP_INCLUDE_DIR})
target_link_libraries(accelcal_device_writers PUBLIC accelcal::core ${LIBZIP_LIBRARY})

# The identifiability study's simulated recordings (posture layouts with a known truth).
add_library(accelcal_posture_study STATIC support/posture_study.cpp)
target_include_directories(accelcal_posture_study PUBLIC support)
target_link_libraries(accelcal_posture_study PUBLIC accelcal::core)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(fuzz)

# The Debian package, built, installed and run (needs root or passwordless sudo).
add_test(NAME package_installs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package_installs PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# setup.sh installs every Debian package the build used, and the check says when not.
add_test(NAME package_list_complete
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package_list.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(package_list_complete PROPERTIES SKIP_RETURN_CODE 77)

# The file types the package declares, compiled by shared-mime-info and asked through Qt.
accelcal_add_test(test_file_types SOURCES packaging/test_file_types.cpp)
set_target_properties(test_file_types PROPERTIES AUTOMOC ON)
target_compile_definitions(test_file_types PRIVATE ACCELCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# libaccelcal installed and used by a program of its own through find_package(accelcal),
# built by the same compiler (and, in the sanitizer build, with the same sanitizers, which
# the instrumented library needs).
set(example_cmake_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(ACCELCAL_SANITIZE)
    list(APPEND example_cmake_args -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
                                   -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
add_test(NAME library_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_library_example.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:accelcal-cli> ${example_cmake_args})

# Every C++ file follows .clang-format.
add_test(NAME source_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_source_format.sh ${CMAKE_SOURCE_DIR})

# The Python module (tests/python, pytest): against accelcal-cli on the real recordings.
if(TARGET accelcal_python)
    add_test(NAME python_module
             COMMAND ${ACCELCAL_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/bindings/python;ACCELCAL_CLI=$<TARGET_FILE:accelcal-cli>;ACCELCAL_SHARED_DIR=${ACCELCAL_SHARED_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# The cluster recipes (packaging/cluster): Slurm through a stub sbatch that runs the
# array's tasks one after another; GNU parallel and Snakemake on this machine.
foreach(recipe slurm_recipe parallel_recipe snakemake)
    add_test(NAME cluster_${recipe}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_${recipe}.sh $<TARGET_FILE:accelcal-cli> ${CMAKE_SOURCE_DIR})
    set_tests_properties(cluster_${recipe} PROPERTIES TIMEOUT 300)
endforeach()

# The R package over accelcal-cli (bindings/r): R CMD INSTALL into a scratch library, its
# testthat tests and R CMD check.
add_test(NAME r_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/r/test_r_package.sh $<TARGET_FILE:accelcal-cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(r_package PROPERTIES TIMEOUT 300)
