// SPDX-License-Identifier: GPL-3.0-or-later
// A VTK render window that draws into an OpenGL context of its own, made with Mesa's
// surfaceless EGL platform: it needs no display and no window, so the same rendering
// serves the desktop application (as an image in a plain widget, which keeps the main
// window out of OpenGL compositing) and the command line on a cluster node (docs/building.md:
// Debian's VTK is GLX-only, OSMesa crashes it, a surfaceless EGL context works).
#pragma once

#include <QImage>

#include <vtkSmartPointer.h>

#include <memory>
#include <string>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace accelcal::ui {

class OffscreenVtk {
public:
    /// Throws std::runtime_error (saying why) when no OpenGL context can be made.
    OffscreenVtk();
    ~OffscreenVtk();
    OffscreenVtk(const OffscreenVtk&) = delete;
    OffscreenVtk& operator=(const OffscreenVtk&) = delete;

    vtkGenericOpenGLRenderWindow* window() const { return window_; }
    vtkRenderer* renderer() const { return renderer_; }
    /// Renders at this size (device pixels) and reads the frame back.
    QImage render(int width, int height);

private:
    struct Context;
    std::unique_ptr<Context> context_;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkRenderer> renderer_;
};

}  // namespace accelcal::ui
