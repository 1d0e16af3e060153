# The Qt 6 widgets of the desktop application.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts)
find_package(OpenGL REQUIRED COMPONENTS EGL)
# Always name the components: without them VTK's config asks for Qt 5 (STACK.md).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources RenderingCore
             RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle IOImage)
set(CMAKE_AUTOMOC ON)

add_library(accelcal_ui STATIC
    background_task.cpp
    session.cpp
    view_range.cpp
    time_chart_view.cpp
    still_shading.cpp
    time_plot.cpp
    sd_plot.cpp
    sd_histogram.cpp
    coverage_panel.cpp
    metadata_panel.cpp
    main_window.cpp
    offscreen_vtk.cpp
    vtk_view.cpp
    sphere_scene.cpp
    sphere_view.cpp
    results_panel.cpp
)
add_library(accelcal::ui ALIAS accelcal_ui)
target_include_directories(accelcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_ui PUBLIC accelcal::core Qt6::Widgets Qt6::Charts OpenGL::EGL
                                          ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS accelcal_ui MODULES ${VTK_LIBRARIES})
