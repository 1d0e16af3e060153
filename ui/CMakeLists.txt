# The Qt 6 widgets of the desktop application.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts)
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
)
add_library(accelcal::ui ALIAS accelcal_ui)
target_include_directories(accelcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_ui PUBLIC accelcal::core Qt6::Widgets Qt6::Charts)
