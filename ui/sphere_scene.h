// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK scene of still-window means on the unit sphere, with no widget: a translucent
// (or wireframe) sphere, its axes, the ±0.3 g circles of the coverage test, the points
// before (orange) and after (blue) calibration, a marker and a legend. The sphere view
// shows it interactively; the report renders it offscreen.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;
class vtkBillboardTextActor3D;

namespace accelcal::ui {

class SphereScene {
public:
    static constexpr int kRaw = 0, kCorrected = 1, kSphere = 2;

    /// Builds the scene in renderer; sphereCriterionG places the coverage circles.
    SphereScene(vtkRenderer* renderer, double sphereCriterionG);

    /// The points of a layer (kRaw or kCorrected), in g.
    void setPoints(int layer, const std::vector<std::array<double, 3>>& points);
    int pointCount(int layer) const;
    std::array<double, 3> point(int layer, int i) const;

    /// Colours by a value per point of each layer (sized as its points), on a hue ramp
    /// from hueLow to hueHigh over [low, high], with a legend titled title.
    void colourByValues(const std::array<std::vector<float>, 2>& values, double low, double high,
                        double hueLow, double hueHigh, const std::string& title);
    /// Colours by layer (orange raw, blue corrected), with a legend that says so.
    void colourByLayer();
    std::string legendTitle() const;  // "" when colouring by layer
    /// The "orange: raw, blue: corrected" line (off for pictures of one layer).
    void showLayerLegend(bool show);
    /// What the blue points are ("corrected", "the refused fit, not applied"...).
    void setCorrectedLabel(const std::string& label);
    std::string layerLegendText() const;

    void setLayerVisible(int layer, bool visible);
    bool layerVisible(int layer) const { return shown_[layer]; }
    /// While the camera moves, each layer draws a subsample (see kPreviewPointsPerLayer).
    void setMoving(bool moving);
    void setWireframe(bool wireframe);
    void resetCamera();
    void viewAlong(int axis);  // 0 x, 1 y, 2 z
    /// Marks a point of a layer (index -1: no mark).
    void mark(int layer, int index);

    /// Display coordinates (VTK's: pixels from the bottom left) of a layer's point.
    std::array<double, 2> displayPosition(int layer, int i) const;
    /// The raw or corrected point nearest display position (x, y), -1 when none is close.
    int pick(double x, double y) const;

private:
    void showPoints();
    vtkRenderer* renderer_;
    vtkSmartPointer<vtkPolyData> points_[2];    // every point of each layer
    vtkSmartPointer<vtkPolyData> previews_[2];  // the same points, fewer of them drawn
    vtkSmartPointer<vtkActor> pointActors_[2], previewActors_[2];
    vtkSmartPointer<vtkActor> sphere_, axes_, marker_;
    vtkSmartPointer<vtkScalarBarActor> legend_;
    vtkSmartPointer<vtkTextActor> layerLegend_;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> axisLabels_;
    bool shown_[3] = {true, true, true};
    bool moving_ = false;
    bool byValues_ = false;
    bool layerLegendShown_ = true;
};

}  // namespace accelcal::ui
