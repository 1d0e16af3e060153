# SPDX-License-Identifier: GPL-3.0-or-later
# The Qt 6 side of accelcal: the report (Qt Gui and VTK, no widgets: the command line
# draws it on machines without a screen) and the widgets of the desktop application.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts)
find_package(OpenGL REQUIRED COMPONENTS EGL)
# Always name the components: without them VTK's config asks for Qt 5 (docs/building.md).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources RenderingCore
             RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle IOImage)
set(CMAKE_AUTOMOC ON)

add_library(accelcal_report STATIC
    offscreen_vtk.cpp
    sphere_scene.cpp
    coefficient_text.cpp
    report.cpp
)
add_library(accelcal::report ALIAS accelcal_report)
target_include_directories(accelcal_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_report PUBLIC accelcal::core Qt6::Gui OpenGL::EGL ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS accelcal_report MODULES ${VTK_LIBRARIES})

add_library(accelcal_ui STATIC
    background_task.cpp
    session.cpp
    view_range.cpp
    time_chart_view.cpp
    still_shading.cpp
    overlay_bands.cpp
    residual_plot.cpp
    csv_import_dialog.cpp
    time_plot.cpp
    sd_plot.cpp
    sd_histogram.cpp
    coverage_panel.cpp
    metadata_panel.cpp
    main_window.cpp
    vtk_view.cpp
    sphere_view.cpp
    results_panel.cpp
    study_model.cpp
    study_filter.cpp
    sphere_glyph.cpp
    study_window.cpp
    device_plot.cpp
    study_overview.cpp
)
add_library(accelcal::ui ALIAS accelcal_ui)
target_include_directories(accelcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_ui PUBLIC accelcal::report Qt6::Widgets Qt6::Charts PRIVATE accelcal::core_internal)
vtk_module_autoinit(TARGETS accelcal_ui MODULES ${VTK_LIBRARIES})
