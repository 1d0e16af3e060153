# SPDX-License-Identifier: GPL-3.0-or-later
# Installation beyond the programs, and the Debian package (cpack -G DEB, or the
# "package" target): the desktop entry, the AppStream metadata, the README.
install(FILES org.accelcal.accelcal.desktop DESTINATION share/applications)
install(FILES org.accelcal.accelcal.metainfo.xml DESTINATION share/metainfo)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/accelcal)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME accelcal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "accelcal developers <accelcal@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "accelcal fits each axis' offset, gain and temperature terms from a
recording's still windows (van Hees et al. 2014), checks that the fit can be trusted,
and exports the corrected recording, the coefficients and a PNG report. accelcal is the
desktop application; accelcal-cli calibrates hundreds of files from the command line.")
# The libraries linked, from dpkg-shlibdeps; and what is loaded at run time instead:
# Mesa's EGL and software rasteriser (the 3D view and the report), Qt's platform
# plugins (the offscreen one draws reports without a screen), the report's font.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, qt6-qpa-plugins, fonts-dejavu-core")
include(CPack)
