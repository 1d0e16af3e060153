// SPDX-License-Identifier: GPL-3.0-or-later
// A VTK scene in a plain Qt widget: the scene renders into an offscreen OpenGL context
// (OffscreenVtk) and the widget paints the frame, so the main window never becomes an
// OpenGL-composited window (which costs tens of milliseconds a repaint on a software
// renderer). Mouse and wheel events go to a VTK interactor with a trackball camera;
// renders happen when something changed, at most once per event-loop pass.
#pragma once

#include <QImage>
#include <QWidget>

#include <vtkSmartPointer.h>

#include <memory>

class QTimer;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkRenderWindow;

namespace accelcal::ui {

class OffscreenVtk;

class VtkView : public QWidget {
    Q_OBJECT
public:
    explicit VtkView(QWidget* parent = nullptr);
    ~VtkView() override;

    vtkRenderer* renderer() const;
    vtkRenderWindow* renderWindow() const;
    /// Renders now and returns the frame (for tests and reports).
    QImage frame();
    /// Milliseconds the last render took (VTK and read-back).
    double lastRenderMs() const { return lastRenderMs_; }
    /// Why the 3D view cannot work here ("" when it does).
    const QString& unavailable() const { return unavailable_; }
    /// True while the user moves the camera (a button held, or wheel turns in the last 300 ms).
    bool interacting() const { return interacting_; }
    /// Starts or ends an interaction as the mouse would (for tests and benchmarks).
    void setInteracting(bool interacting);

public slots:
    /// Asks for a new frame (coalesced).
    void requestRender();

signals:
    /// A click (press and release without dragging) at widget coordinates.
    void clicked(QPoint at);
    /// The camera started or stopped moving: scenes may draw less while it moves.
    void interactionChanged(bool interacting);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void renderNow();
    void forward(QMouseEvent* event, unsigned long vtkEvent);

    std::unique_ptr<OffscreenVtk> vtk_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    QImage frame_;
    QString unavailable_;
    bool renderPending_ = false;
    bool interacting_ = false;
    QTimer* wheelEnd_ = nullptr;  // ends a wheel interaction
    QPoint pressAt_;
    double lastRenderMs_ = 0;
};

}  // namespace accelcal::ui
