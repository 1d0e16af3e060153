# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module accelcal (docs/python.md): the Python package accelcal/ and its
# compiled part _accelcal (pybind11) over libaccelcal, assembled in the build tree as
# build/bindings/python/accelcal/ (PYTHONPATH=build/bindings/python imports it) and
# installed into Debian's python3 path by the package python3-accelcal.

# Debian's python3, whose path the package installs into and whose numpy the tests use
# (not another python3 found first on PATH, such as pyenv's).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
# The tests run this python3; the package depends on its version.
set(ACCELCAL_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(ACCELCAL_PYTHON_VERSION_MAJOR ${Python3_VERSION_MAJOR} PARENT_SCOPE)
set(ACCELCAL_PYTHON_VERSION_MINOR ${Python3_VERSION_MINOR} PARENT_SCOPE)
set(ACCELCAL_PYTHON_INSTALL_DIR lib/python3/dist-packages/accelcal
    CACHE STRING "Where the Python package is installed, under the prefix")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/accelcal)
pybind11_add_module(accelcal_python MODULE module.cpp array_samples.cpp python_options.cpp
                    python_progress.cpp)
set_target_properties(accelcal_python PROPERTIES OUTPUT_NAME _accelcal
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(accelcal_python PRIVATE accelcal::core)

set(python_sources __init__.py _error.py recording.py result.py)
set(copied)
foreach(source ${python_sources})
    add_custom_command(OUTPUT ${package_dir}/${source}
        COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/accelcal/${source} ${package_dir}/${source}
        DEPENDS accelcal/${source})
    list(APPEND copied ${package_dir}/${source})
    install(FILES accelcal/${source} DESTINATION ${ACCELCAL_PYTHON_INSTALL_DIR} COMPONENT python)
endforeach()
add_custom_target(accelcal_python_package ALL DEPENDS ${copied})
add_dependencies(accelcal_python accelcal_python_package)
install(TARGETS accelcal_python LIBRARY DESTINATION ${ACCELCAL_PYTHON_INSTALL_DIR} COMPONENT python)
