# SPDX-License-Identifier: GPL-3.0-or-later
# A program of your own on libaccelcal (docs/library.md): with the package accelcal-dev
# installed, or with CMAKE_PREFIX_PATH naming where `cmake --install` put it.
cmake_minimum_required(VERSION 3.25)
project(calibrate_one LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(accelcal 0.2 REQUIRED)
add_executable(calibrate_one calibrate_one.cpp)
target_link_libraries(calibrate_one PRIVATE accelcal::core)
