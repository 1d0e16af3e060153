// SPDX-License-Identifier: GPL-3.0-or-later
#include "offscreen_vtk.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace accelcal::ui {

namespace {

// VTK's GLEW is built for GLX: under EGL its GLX half fails and the window reports
// "GLEW could not be initialized" at every render, though OpenGL itself works. An error
// observer on the window takes its errors instead of VTK's log: that one is dropped, the
// others still go to stderr.
void reportWindowError(vtkObject*, unsigned long, void*, void* message) {
    const char* text = static_cast<const char*>(message);
    if (!text || std::strstr(text, "GLEW could not be initialized")) return;
    std::fputs(text, stderr);
}

}  // namespace

struct OffscreenVtk::Context {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

OffscreenVtk::OffscreenVtk() : context_(std::make_unique<Context>()) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
        throw std::runtime_error("the EGL library has no eglGetPlatformDisplayEXT");
    Context& c = *context_;
    c.display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (c.display == EGL_NO_DISPLAY || !eglInitialize(c.display, &major, &minor))
        throw std::runtime_error("no surfaceless EGL display (is Mesa's libegl-mesa0 installed?)");
    eglBindAPI(EGL_OPENGL_API);
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT,
                                       EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT,
                                       EGL_RED_SIZE,
                                       8,
                                       EGL_GREEN_SIZE,
                                       8,
                                       EGL_BLUE_SIZE,
                                       8,
                                       EGL_DEPTH_SIZE,
                                       24,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint found = 0;
    if (!eglChooseConfig(c.display, configAttributes, &config, 1, &found) || found == 0)
        throw std::runtime_error("no EGL configuration for OpenGL");
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        2,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    c.context = eglCreateContext(c.display, config, EGL_NO_CONTEXT, contextAttributes);
    if (c.context == EGL_NO_CONTEXT)
        throw std::runtime_error("cannot create an OpenGL 3.2 core context with EGL");
    if (!eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, c.context))
        throw std::runtime_error(
            "cannot make the EGL context current (surfaceless contexts unsupported?)");

    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    window_->AddRenderer(renderer_);
    vtkNew<vtkCallbackCommand> errors;
    errors->SetCallback(reportWindowError);
    window_->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkCallbackCommand> makeCurrent;
    makeCurrent->SetClientData(context_.get());
    makeCurrent->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
        auto* ctx = static_cast<Context*>(data);
        eglMakeCurrent(ctx->display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx->context);
    });
    window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
    vtkNew<vtkCallbackCommand> isCurrent;
    isCurrent->SetClientData(context_.get());
    isCurrent->SetCallback([](vtkObject*, unsigned long, void* data, void* call) {
        *static_cast<bool*>(call) = eglGetCurrentContext() == static_cast<Context*>(data)->context;
    });
    window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);
    window_->SetSize(64, 64);
    window_->SetOwnContext(0);
    window_->SetReadyForRendering(true);
    window_->SetFrameBlitModeToNoBlit();
    window_->OpenGLInitContext();
}

OffscreenVtk::~OffscreenVtk() {
    if (window_) {
        window_->MakeCurrent();
        window_->Finalize();
    }
    if (context_->context != EGL_NO_CONTEXT) {
        eglMakeCurrent(context_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(context_->display, context_->context);
    }
}

QImage OffscreenVtk::render(int width, int height) {
    width = std::max(width, 16);
    height = std::max(height, 16);
    window_->MakeCurrent();
    window_->SetSize(width, height);
    window_->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    window_->GetRGBACharPixelData(0, 0, width - 1, height - 1, 1, pixels);
    // VTK's rows run bottom to top, and its background alpha is 0: flip, and opaque.
    QImage image(width, height, QImage::Format_RGBA8888);
    const unsigned char* src = pixels->GetPointer(0);
    for (int y = 0; y < height; ++y) {
        unsigned char* row = image.scanLine(height - 1 - y);
        std::memcpy(row, src + static_cast<std::size_t>(y) * width * 4,
                    static_cast<std::size_t>(width) * 4);
        for (int x = 0; x < width; ++x)
            row[4 * x + 3] = 255;
    }
    return image;
}

}  // namespace accelcal::ui
