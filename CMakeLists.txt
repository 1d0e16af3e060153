# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
# C is needed too: VTK's config looks for MPI::MPI_C (docs/building.md).
project(accelcal VERSION 0.2.0 LANGUAGES C CXX
        DESCRIPTION "Auto-calibration of wrist-worn accelerometer recordings")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACCELCAL_BUILD_TESTS "Build the Qt Test suite and the benchmarks" ON)
# Reliability builds (README, "Sanitizers and fuzzing"): the whole project with
# AddressSanitizer + UndefinedBehaviorSanitizer, and the readers' libFuzzer targets.
option(ACCELCAL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ACCELCAL_FUZZ "Build the fuzz targets with libFuzzer (clang only)" OFF)
# The Python module (bindings/python): not in the sanitizer build, whose instrumented
# module an uninstrumented python3 cannot load.
if(ACCELCAL_SANITIZE)
    set(python_default OFF)
else()
    set(python_default ON)
endif()
option(ACCELCAL_PYTHON "Build the Python module accelcal" ${python_default})
# Where the real recordings and GGIR golden cases live (never copied into the repo).
set(ACCELCAL_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder")

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 warns falsely about std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-restrict)
endif()

if(ACCELCAL_SANITIZE)
    # Any undefined behaviour stops the program, so a test cannot pass over it.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                        -gline-tables-only)
    add_link_options(-fsanitize=address,undefined)
endif()
if(ACCELCAL_FUZZ AND NOT (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND ACCELCAL_SANITIZE))
    message(FATAL_ERROR "ACCELCAL_FUZZ needs clang (libFuzzer) and ACCELCAL_SANITIZE: "
                        "-DCMAKE_CXX_COMPILER=clang++ -DACCELCAL_SANITIZE=ON")
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(resources)  # before app/: the GUI embeds the icon drawn here
add_subdirectory(app)
if(ACCELCAL_PYTHON)
    add_subdirectory(bindings/python)
endif()
add_subdirectory(packaging)
if(ACCELCAL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
