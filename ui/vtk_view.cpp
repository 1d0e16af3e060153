// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtk_view.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

#include <stdexcept>

#include "offscreen_vtk.h"

namespace accelcal::ui {

VtkView::VtkView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::StrongFocus);
    try {
        vtk_ = std::make_unique<OffscreenVtk>();
    } catch (const std::exception& e) {
        unavailable_ = tr("The 3D view is not available: %1").arg(QString::fromUtf8(e.what()));
        return;
    }
    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(vtk_->window());
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor_->SetInteractorStyle(style);
    // The interactor asks for renders; they happen once per event-loop pass.
    interactor_->EnableRenderOff();
    vtkNew<vtkCallbackCommand> render;
    render->SetClientData(this);
    render->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        static_cast<VtkView*>(self)->requestRender();
    });
    interactor_->AddObserver(vtkCommand::RenderEvent, render);
    wheelEnd_ = new QTimer(this);
    wheelEnd_->setSingleShot(true);
    wheelEnd_->setInterval(300);
    connect(wheelEnd_, &QTimer::timeout, this, [this] { setInteracting(false); });
}

void VtkView::setInteracting(bool interacting) {
    if (interacting == interacting_) return;
    interacting_ = interacting;
    emit interactionChanged(interacting);
    requestRender();
}

VtkView::~VtkView() = default;

vtkRenderer* VtkView::renderer() const {
    return vtk_ ? vtk_->renderer() : nullptr;
}
vtkRenderWindow* VtkView::renderWindow() const {
    return vtk_ ? vtk_->window() : nullptr;
}

void VtkView::requestRender() {
    if (renderPending_ || !vtk_) return;
    renderPending_ = true;
    QTimer::singleShot(0, this, [this] {
        if (renderPending_) renderNow();
    });
}

void VtkView::renderNow() {
    renderPending_ = false;
    if (!vtk_) return;
    QElapsedTimer timer;
    timer.start();
    const double dpr = devicePixelRatioF();
    frame_ = vtk_->render(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    frame_.setDevicePixelRatio(dpr);
    lastRenderMs_ = timer.nsecsElapsed() / 1e6;
    update();
}

QImage VtkView::frame() {
    renderNow();
    return frame_;
}

void VtkView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    if (!vtk_) {
        p.fillRect(rect(), palette().window());
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, unavailable_);
        return;
    }
    if (frame_.isNull() || frame_.size() / frame_.devicePixelRatio() != size()) {
        p.fillRect(rect(), Qt::white);
        requestRender();
    }
    if (!frame_.isNull()) p.drawImage(QPoint(0, 0), frame_);
}

void VtkView::resizeEvent(QResizeEvent*) {
    if (!interactor_) return;
    const double dpr = devicePixelRatioF();
    interactor_->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    requestRender();
}

void VtkView::forward(QMouseEvent* e, unsigned long vtkEvent) {
    if (!interactor_) return;
    const double dpr = devicePixelRatioF();
    interactor_->SetEventInformationFlipY(static_cast<int>(e->position().x() * dpr),
                                          static_cast<int>(e->position().y() * dpr),
                                          (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    interactor_->InvokeEvent(vtkEvent, e);
}

void VtkView::mousePressEvent(QMouseEvent* e) {
    pressAt_ = e->pos();
    switch (e->button()) {
        case Qt::LeftButton:
            forward(e, vtkCommand::LeftButtonPressEvent);
            break;
        case Qt::MiddleButton:
            forward(e, vtkCommand::MiddleButtonPressEvent);
            break;
        case Qt::RightButton:
            forward(e, vtkCommand::RightButtonPressEvent);
            break;
        default:
            break;
    }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
    // A drag, not a click: the camera moves from here on.
    if (e->buttons() != Qt::NoButton && (e->pos() - pressAt_).manhattanLength() > 3)
        setInteracting(true);
    forward(e, vtkCommand::MouseMoveEvent);
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
    switch (e->button()) {
        case Qt::LeftButton:
            forward(e, vtkCommand::LeftButtonReleaseEvent);
            break;
        case Qt::MiddleButton:
            forward(e, vtkCommand::MiddleButtonReleaseEvent);
            break;
        case Qt::RightButton:
            forward(e, vtkCommand::RightButtonReleaseEvent);
            break;
        default:
            break;
    }
    if (e->buttons() == Qt::NoButton) setInteracting(false);
    if (e->button() == Qt::LeftButton && (e->pos() - pressAt_).manhattanLength() <= 3)
        emit clicked(e->pos());
}

void VtkView::wheelEvent(QWheelEvent* e) {
    if (!interactor_) return;
    const double dpr = devicePixelRatioF();
    interactor_->SetEventInformationFlipY(static_cast<int>(e->position().x() * dpr),
                                          static_cast<int>(e->position().y() * dpr), 0, 0);
    setInteracting(true);
    wheelEnd_->start();
    interactor_->InvokeEvent(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                     : vtkCommand::MouseWheelBackwardEvent,
                             e);
}

}  // namespace accelcal::ui
