# SPDX-License-Identifier: GPL-3.0-or-later
# Installation beyond the programs, and the Debian package (cpack -G DEB, or the
# "package" target): the desktop entry, AppStream metadata, file types, man pages, bash
# completion, the documentation, the licence and the machine-readable copyright.

# Who answers for the package, and where the project lives: one place for both.
set(ACCELCAL_MAINTAINER "The accelcal developers <maintainers@users.noreply.accelcal.example>"
    CACHE STRING "The Debian package's Maintainer field")
set(ACCELCAL_HOMEPAGE "https://accelcal.example/" CACHE STRING "The project's home page")
set(ACCELCAL_RELEASE_DATE "2026-12-16")

install(FILES org.accelcal.accelcal.desktop DESTINATION share/applications)
configure_file(org.accelcal.accelcal.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/org.accelcal.accelcal.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/org.accelcal.accelcal.metainfo.xml DESTINATION share/metainfo)
install(FILES accelcal-mime.xml DESTINATION share/mime/packages RENAME accelcal.xml)
install(FILES accelcal-cli.bash-completion DESTINATION share/bash-completion/completions RENAME accelcal-cli)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR}/CITATION.cff
        DESTINATION share/doc/accelcal)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION share/doc/accelcal/docs FILES_MATCHING PATTERN "*.md")
install(FILES debian/copyright DESTINATION share/doc/accelcal)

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
install(FILES ${man}/accelcal-cli.1.gz ${man}/accelcal.1.gz DESTINATION share/man/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION share/doc/accelcal)

set(CPACK_GENERATOR DEB)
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
# CPack indents the lines for Debian and turns the empty one into its " ." separator.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "accelcal fits each axis' offset, gain and temperature terms of a
wearable accelerometer from the recording's own still windows (van Hees et
al. 2014, as GGIR's g.calibrate does), refuses calibrations the still data
cannot determine, and exports the corrected recording, the coefficients
(JSON, and the CSV GGIR takes as backup.cal.coef) and a one-page PNG report.
It reads Axivity .cwa, GENEActiv .bin, ActiGraph .gt3x, ActiLife CSV and
plain CSV.

accelcal is the desktop application; accelcal-cli calibrates hundreds of
files from the command line.")
# The libraries linked, from dpkg-shlibdeps; and what is loaded at run time instead:
# Mesa's EGL and software rasteriser (the 3D view and the report), Qt's platform
# plugins (the offscreen one draws reports without a screen), the report's font.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, qt6-qpa-plugins, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bash-completion, shared-mime-info")
include(CPack)
