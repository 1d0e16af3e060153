# SPDX-License-Identifier: GPL-3.0-or-later
# Installation beyond the programs, and the Debian package (cpack -G DEB, or the
# "package" target): the desktop entry, AppStream metadata, file types, man pages, bash
# completion, the documentation, the licence and the machine-readable copyright.

# Who answers for the package, and where the project lives: one place for both.
set(ACCELCAL_MAINTAINER "The accelcal developers <maintainers@users.noreply.accelcal.example>"
    CACHE STRING "The Debian package's Maintainer field")
set(ACCELCAL_HOMEPAGE "https://accelcal.example/" CACHE STRING "The project's home page")
set(ACCELCAL_RELEASE_DATE "2026-12-16")

# Five Debian packages, one per install component (CPACK_COMPONENTS_ALL below):
#   accelcal-cli    the command line, its man page and completion, the documentation;
#                   what a cluster node installs (no Qt, VTK or EGL)
#   accelcal        the desktop application and the report plugin accelcal-cli --report loads
#   libaccelcal0.2  the engine, libaccelcal.so.0.2 (the soname carries the minor version)
#   accelcal-dev    its headers, the .so link and the CMake package (docs/library.md)
#   python3-accelcal  the Python module accelcal, for Debian's python3 (docs/python.md)
set(ACCELCAL_LIBRARY_PACKAGE libaccelcal${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(ACCELCAL_DOC_DIR share/doc/accelcal-cli)
install(FILES org.accelcal.accelcal.desktop DESTINATION share/applications COMPONENT desktop)
configure_file(org.accelcal.accelcal.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/org.accelcal.accelcal.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/org.accelcal.accelcal.metainfo.xml DESTINATION share/metainfo COMPONENT desktop)
install(FILES accelcal-mime.xml DESTINATION share/mime/packages RENAME accelcal.xml COMPONENT desktop)
install(FILES accelcal-cli.bash-completion DESTINATION share/bash-completion/completions RENAME accelcal-cli COMPONENT cli)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR}/CITATION.cff
        DESTINATION ${ACCELCAL_DOC_DIR} COMPONENT cli)
# The cluster recipes, where a node that has accelcal-cli finds them.
install(PROGRAMS cluster/slurm-calibrate.sh cluster/slurm-submit.sh cluster/parallel-calibrate.sh
        DESTINATION share/accelcal-cli/cluster COMPONENT cli)
install(FILES cluster/Snakefile cluster/snakemake-config.yaml cluster/README.md
        DESTINATION share/accelcal-cli/cluster COMPONENT cli)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${ACCELCAL_DOC_DIR}/docs COMPONENT cli
        FILES_MATCHING PATTERN "*.md" PATTERN "*.cpp" PATTERN "CMakeLists.txt")

# Man pages from the programs' own --help (help2man), and the changelogs Debian expects
# (CHANGELOG.md for people, changelog.gz in Debian's format for the tools), compressed
# reproducibly.
find_program(HELP2MAN help2man REQUIRED)
find_program(GZIP gzip REQUIRED)
set(man ${CMAKE_CURRENT_BINARY_DIR}/man)
add_custom_command(OUTPUT ${man}/accelcal-cli.1.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${man}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make-man-page.sh $<TARGET_FILE:accelcal-cli>
            "auto-calibrate accelerometer recordings from the command line" ${man}/accelcal-cli.1.gz
            calibrate summarize simulate
    DEPENDS accelcal-cli make-man-page.sh
    COMMENT "Writing the accelcal-cli man page")
add_custom_command(OUTPUT ${man}/accelcal.1.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${man}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make-man-page.sh $<TARGET_FILE:accelcal>
            "auto-calibrate accelerometer recordings, looking at them" ${man}/accelcal.1.gz
    DEPENDS accelcal make-man-page.sh
    COMMENT "Writing the accelcal man page")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
    COMMAND ${GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
    DEPENDS debian/changelog)
add_custom_target(documentation ALL DEPENDS ${man}/accelcal-cli.1.gz ${man}/accelcal.1.gz ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES ${man}/accelcal-cli.1.gz DESTINATION share/man/man1 COMPONENT cli)
install(FILES ${man}/accelcal.1.gz DESTINATION share/man/man1 COMPONENT desktop)
# Debian wants each package's own copyright and changelog.
set(package_components cli:accelcal-cli desktop:accelcal library:${ACCELCAL_LIBRARY_PACKAGE} development:accelcal-dev)
if(ACCELCAL_PYTHON)
    list(APPEND package_components python:python3-accelcal)
endif()
foreach(component_package ${package_components})
    string(REPLACE ":" ";" pair ${component_package})
    list(GET pair 0 component)
    list(GET pair 1 package)
    install(FILES debian/copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION share/doc/${package}
            COMPONENT ${component})
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL cli desktop library development)
if(ACCELCAL_PYTHON)
    list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_PACKAGE_NAME accelcal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "auto-calibration of wrist-worn accelerometer recordings")
set(CPACK_PACKAGE_CONTACT "${ACCELCAL_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ACCELCAL_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${ACCELCAL_HOMEPAGE}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The libraries linked, from dpkg-shlibdeps, which finds libaccelcal in the build tree
# (it is not installed yet when the packages are made); the dependency on its package
# is written out below, with the exact version, since its C++ ABI is the build's.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/core)
set(library_depends "${ACCELCAL_LIBRARY_PACKAGE} (= ${PROJECT_VERSION})")
set(about "accelcal fits each axis' offset, gain and temperature terms of a
wearable accelerometer from the recording's own still windows (van Hees et
al. 2014, as GGIR's g.calibrate does), refuses calibrations the still data
cannot determine, and exports the corrected recording, the coefficients
(JSON, and the CSV GGIR takes as backup.cal.coef) and a one-page PNG report.
It reads Axivity .cwa, GENEActiv .bin, ActiGraph .gt3x, ActiLife CSV and
plain CSV.")
# CPack indents the lines for Debian and turns the empty ones into its " ." separator.
set(CPACK_DEBIAN_CLI_PACKAGE_NAME accelcal-cli)
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
set(CPACK_DEBIAN_CLI_PACKAGE_DEPENDS "${library_depends}")
set(CPACK_DEBIAN_CLI_PACKAGE_RECOMMENDS "bash-completion")
set(CPACK_DEBIAN_CLI_PACKAGE_SUGGESTS "accelcal")
set(CPACK_COMPONENT_CLI_DESCRIPTION "auto-calibration of accelerometer recordings: command line
${about}

This package is the command line, for hundreds of files and for cluster
nodes: it needs no Qt, VTK or graphics stack. Its --report option draws
the PNG report with the plugin of the package accelcal.")
# What the desktop loads at run time rather than links: Mesa's EGL and software
# rasteriser (the 3D view and the report), Qt's platform plugins (the offscreen one draws
# reports without a screen), the report's font.
set(CPACK_DEBIAN_DESKTOP_PACKAGE_NAME accelcal)
set(CPACK_DEBIAN_DESKTOP_PACKAGE_SECTION science)
set(CPACK_DEBIAN_DESKTOP_PACKAGE_DEPENDS
    "${library_depends}, accelcal-cli (= ${PROJECT_VERSION}), libegl-mesa0, libgl1-mesa-dri, qt6-qpa-plugins, fonts-dejavu-core")
set(CPACK_DEBIAN_DESKTOP_PACKAGE_RECOMMENDS "shared-mime-info")
set(CPACK_COMPONENT_DESKTOP_DESCRIPTION "auto-calibration of accelerometer recordings: desktop application
${about}

This package is the desktop application (look at the recording, set the
stillness threshold visually, see the still points on the unit sphere)
and the report plugin that accelcal-cli --report loads.")
set(CPACK_DEBIAN_LIBRARY_PACKAGE_NAME ${ACCELCAL_LIBRARY_PACKAGE})
set(CPACK_DEBIAN_LIBRARY_PACKAGE_SECTION libs)
# Its shlibs file (other packages built against it depend on this exact version), and
# the ldconfig trigger Debian asks of a package with a library in /usr/lib.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY "=")
configure_file(debian/libaccelcal.triggers ${CMAKE_CURRENT_BINARY_DIR}/library/triggers COPYONLY)
set(CPACK_DEBIAN_LIBRARY_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_BINARY_DIR}/library/triggers)
set(CPACK_COMPONENT_LIBRARY_DESCRIPTION "auto-calibration of accelerometer recordings: shared library
${about}

This package is the engine both programs use, libaccelcal.")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME accelcal-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "${library_depends}, nlohmann-json3-dev")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "auto-calibration of accelerometer recordings: development files
${about}

This package holds the headers of libaccelcal and its CMake package:
find_package(accelcal) gives the target accelcal::core.")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-accelcal)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
# The compiled part is built for this python3's minor version (its ABI tag is in the
# file name), so the package takes that version only.
set(python_version ${ACCELCAL_PYTHON_VERSION_MAJOR}.${ACCELCAL_PYTHON_VERSION_MINOR})
math(EXPR python_next_minor "${ACCELCAL_PYTHON_VERSION_MINOR} + 1")
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "${library_depends}, python3 (>= ${python_version}~), python3 (<< ${ACCELCAL_PYTHON_VERSION_MAJOR}.${python_next_minor}), python3-numpy")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-pandas")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "auto-calibration of accelerometer recordings: Python module
${about}

This package is the Python module accelcal: recordings read into numpy
arrays, calibrated into the same JSON result accelcal-cli writes, and
the coefficients in GGIR's, actipy's and biobank's forms.")
include(CPack)
