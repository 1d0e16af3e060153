// SPDX-License-Identifier: GPL-3.0-or-later
// The still-window means on the unit sphere, in VTK: before calibration and after,
// against a translucent or wireframe sphere with its axes and the ±0.3 g coverage
// circles. Layers can be toggled; points coloured by layer, temperature, residual
// (||v|| - 1) or time, with a legend; rotate, zoom and pan with the mouse, reset or look
// along an axis; a click picks a window, and the picked window is marked.
#pragma once

#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QTimer;
class QLabel;

namespace accelcal::ui {

class Session;
class SphereScene;
class VtkView;

class SphereView : public QWidget {
    Q_OBJECT
public:
    enum class Colouring { Layer, Temperature, Residual, Time };

    explicit SphereView(Session* session, QWidget* parent = nullptr);
    ~SphereView() override;
    VtkView* view() const { return view_; }

    void setColouring(Colouring colouring);
    Colouring colouring() const { return colouring_; }
    void setLayerVisible(int layer, bool visible);  // 0 raw, 1 corrected, 2 sphere
    bool layerVisible(int layer) const;
    void setWireframe(bool wireframe);
    void resetCamera();
    void viewAlong(int axis);  // 0 x, 1 y, 2 z

    /// Points shown in a layer (0 raw, 1 corrected).
    int pointCount(int layer) const;
    /// Widget coordinates of a layer's point i (for tests), as the camera sees it now.
    QPoint screenPosition(int layer, int i) const;
    /// The legend's title ("" when colouring by layer).
    QString legendTitle() const;
    /// The line that says what orange and blue are (what the blue points are applied as).
    QString layerLegend() const;
    /// Draws each point at 1 + factor * (||v|| - 1) along its direction: a 25 mg
    /// miscalibration is 3 px at 1x and a visible ring at 20x.
    void setResidualScale(double factor);
    double residualScale() const { return residualScale_; }

public slots:
    void rebuild();
    /// Rebuilds soon, once for a burst of changes (a threshold being dragged).
    void scheduleRebuild();

signals:
    /// The user clicked a window's point (index into the session's windows).
    void windowPicked(int window);

private:
    void pick(QPoint at);
    void markSelection();
    void applyColours();

    Session* session_;
    VtkView* view_;
    QComboBox* colouringBox_;
    QLabel* hint_;
    Colouring colouring_ = Colouring::Layer;
    double residualScale_ = 1;
    std::unique_ptr<SphereScene> scene_;  // none when this machine has no OpenGL
    std::vector<int> windows_;            // point i of each layer is window windows_[i]
    QTimer* rebuildTimer_ = nullptr;
};

}  // namespace accelcal::ui
