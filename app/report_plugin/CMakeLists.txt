# SPDX-License-Identifier: GPL-3.0-or-later
# The report plugin accelcal-cli loads for --report (report_plugin.h). It lands where the
# command line looks for it: lib/accelcal/ beside its bin/ folder, in the build tree
# (app/lib/accelcal, beside app/cli) as installed (/usr/lib/accelcal).
add_library(accelcal_report_plugin MODULE plugin.cpp)
target_link_libraries(accelcal_report_plugin PRIVATE accelcal::report)
set_target_properties(accelcal_report_plugin PROPERTIES
    PREFIX "" OUTPUT_NAME accelcal-report
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app/lib/accelcal)
install(TARGETS accelcal_report_plugin LIBRARY DESTINATION lib/accelcal COMPONENT desktop)

# The contract alone, for the command line (no Qt, no VTK).
add_library(accelcal_report_plugin_contract INTERFACE)
target_include_directories(accelcal_report_plugin_contract INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_report_plugin_contract INTERFACE accelcal::core)
