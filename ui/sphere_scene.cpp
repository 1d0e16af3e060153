// SPDX-License-Identifier: GPL-3.0-or-later
#include "sphere_scene.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace accelcal::ui {

namespace {

const double kRawColour[3] = {0.93, 0.49, 0.13};        // orange
const double kCorrectedColour[3] = {0.12, 0.40, 0.80};  // blue
const double kAxisColour[3][3] = {{0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {0.12, 0.47, 0.71}};
// While the camera moves each layer draws at most this many points: a software renderer
// takes about 1 µs a point, so a week's 60 000 windows a layer would rotate at 8 frames/s.
constexpr vtkIdType kPreviewPointsPerLayer = 8000;

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

// Lines as poly data, coloured per line.
vtkSmartPointer<vtkPolyData> lines(const std::vector<std::vector<std::array<double, 3>>>& polylines,
                                   const std::vector<std::array<double, 3>>& colours) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetNumberOfComponents(3);
    for (std::size_t l = 0; l < polylines.size(); ++l) {
        const auto& line = polylines[l];
        cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
        for (const auto& p : line) {
            cells->InsertCellPoint(points->InsertNextPoint(p.data()));
            rgb->InsertNextTuple3(colours[l][0] * 255, colours[l][1] * 255, colours[l][2] * 255);
        }
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetLines(cells);
    data->GetPointData()->SetScalars(rgb);
    return data;
}

// One vertex cell for every stride-th point.
vtkSmartPointer<vtkCellArray> everyNth(vtkIdType points, vtkIdType stride) {
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < points; i += stride) {
        verts->InsertNextCell(1);
        verts->InsertCellPoint(i);
    }
    return verts;
}

}  // namespace

SphereScene::SphereScene(vtkRenderer* renderer, double criterionG) : renderer_(renderer) {
    vtkRenderer* r = renderer_;
    r->SetBackground(1, 1, 1);
    auto source = vtkSmartPointer<vtkSphereSource>::New();
    source->SetRadius(1.0);
    source->SetThetaResolution(48);
    source->SetPhiResolution(24);
    source->Update();
    sphere_ = actorFor(source->GetOutput());
    sphere_->GetProperty()->SetColor(0.75, 0.78, 0.82);
    sphere_->PickableOff();
    setWireframe(false);
    r->AddActor(sphere_);
    // Axes from -1.3 to +1.3 g, and the coverage circles at ±criterion of each axis.
    std::vector<std::vector<std::array<double, 3>>> polylines;
    std::vector<std::array<double, 3>> colours;
    const double radius = std::sqrt(1 - criterionG * criterionG);
    for (int axis = 0; axis < 3; ++axis) {
        std::array<double, 3> a{0, 0, 0}, b{0, 0, 0};
        a[axis] = -1.3;
        b[axis] = 1.3;
        polylines.push_back({a, b});
        colours.push_back({kAxisColour[axis][0], kAxisColour[axis][1], kAxisColour[axis][2]});
        for (double side : {-criterionG, criterionG}) {
            std::vector<std::array<double, 3>> circle;
            for (int k = 0; k <= 96; ++k) {
                const double phi = 2 * M_PI * k / 96;
                std::array<double, 3> p{};
                p[axis] = side;
                p[(axis + 1) % 3] = radius * std::cos(phi);
                p[(axis + 2) % 3] = radius * std::sin(phi);
                circle.push_back(p);
            }
            polylines.push_back(circle);
            colours.push_back({kAxisColour[axis][0], kAxisColour[axis][1], kAxisColour[axis][2]});
        }
    }
    axes_ = actorFor(lines(polylines, colours));
    axes_->GetProperty()->SetLineWidth(1.5);
    axes_->PickableOff();
    r->AddActor(axes_);
    // The axes named at their positive ends, facing the camera whichever way it turns.
    for (int axis = 0; axis < 3; ++axis) {
        auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        label->SetInput(std::string("+").append(1, static_cast<char>('x' + axis)).c_str());
        double at[3] = {0, 0, 0};
        at[axis] = 1.38;
        label->SetPosition(at);
        label->GetTextProperty()->SetFontSize(15);
        label->GetTextProperty()->BoldOn();
        label->GetTextProperty()->SetColor(kAxisColour[axis][0], kAxisColour[axis][1],
                                           kAxisColour[axis][2]);
        label->PickableOff();
        r->AddActor(label);
        axisLabels_.push_back(label);
    }
    for (int layer = 0; layer < 2; ++layer) {
        const double* colour = layer == kRaw ? kRawColour : kCorrectedColour;
        for (auto* set : {&points_[layer], &previews_[layer]}) {
            *set = vtkSmartPointer<vtkPolyData>::New();
            (*set)->SetPoints(vtkSmartPointer<vtkPoints>::New());
            (*set)->SetVerts(vtkSmartPointer<vtkCellArray>::New());
        }
        pointActors_[layer] = actorFor(points_[layer]);
        previewActors_[layer] = actorFor(previews_[layer]);
        previewActors_[layer]->PickableOff();
        for (vtkActor* actor : {pointActors_[layer].Get(), previewActors_[layer].Get()}) {
            actor->GetProperty()->SetPointSize(4);
            actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
            r->AddActor(actor);
        }
    }
    showPoints();
    auto markerSource = vtkSmartPointer<vtkSphereSource>::New();
    markerSource->SetRadius(0.035);
    markerSource->Update();
    marker_ = actorFor(markerSource->GetOutput());
    marker_->GetProperty()->SetColor(0.95, 0.8, 0.0);
    marker_->PickableOff();
    marker_->VisibilityOff();
    r->AddActor(marker_);
    legend_ = vtkSmartPointer<vtkScalarBarActor>::New();
    legend_->SetNumberOfLabels(5);
    legend_->SetWidth(0.16);
    legend_->SetHeight(0.6);
    legend_->SetPosition(0.8, 0.12);
    legend_->UnconstrainedFontSizeOn();  // readable labels whatever the view's size
    legend_->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    legend_->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    legend_->GetTitleTextProperty()->SetFontSize(12);
    legend_->GetLabelTextProperty()->SetFontSize(11);
    legend_->VisibilityOff();
    r->AddViewProp(legend_);
    layerLegend_ = vtkSmartPointer<vtkTextActor>::New();
    layerLegend_->SetInput("orange: raw   blue: corrected");
    layerLegend_->GetTextProperty()->SetColor(0.2, 0.2, 0.2);
    layerLegend_->GetTextProperty()->SetFontSize(13);
    layerLegend_->SetDisplayPosition(8, 8);
    r->AddViewProp(layerLegend_);
    resetCamera();
}

void SphereScene::setPoints(int layer, const std::vector<std::array<double, 3>>& points) {
    vtkNew<vtkPoints> p;
    const auto n = static_cast<vtkIdType>(points.size());
    p->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
        p->SetPoint(i, points[static_cast<std::size_t>(i)].data());
    points_[layer]->SetPoints(p);
    points_[layer]->SetVerts(everyNth(n, 1));
    previews_[layer]->SetPoints(p);
    previews_[layer]->SetVerts(
        everyNth(n, (n + kPreviewPointsPerLayer - 1) / kPreviewPointsPerLayer));
    for (vtkPolyData* d : {points_[layer].Get(), previews_[layer].Get()})
        d->GetPointData()->SetScalars(nullptr);
}

int SphereScene::pointCount(int layer) const {
    return static_cast<int>(points_[layer]->GetNumberOfPoints());
}

std::array<double, 3> SphereScene::point(int layer, int i) const {
    std::array<double, 3> p{};
    points_[layer]->GetPoint(i, p.data());
    return p;
}

void SphereScene::colourByValues(const std::array<std::vector<float>, 2>& values, double low,
                                 double high, double hueLow, double hueHigh,
                                 const std::string& title) {
    if (!(high > low)) high = low + 1;
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(hueLow, hueHigh);
    lut->SetTableRange(low, high);
    lut->Build();
    for (int layer = 0; layer < 2; ++layer) {
        const auto n = static_cast<vtkIdType>(values[layer].size());
        vtkNew<vtkFloatArray> scalars;
        scalars->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i)
            scalars->SetValue(i, values[layer][static_cast<std::size_t>(i)]);
        const bool fits = n == points_[layer]->GetNumberOfPoints();
        for (vtkPolyData* d : {points_[layer].Get(), previews_[layer].Get()})
            d->GetPointData()->SetScalars(fits ? scalars.Get() : nullptr);
        for (vtkActor* actor : {pointActors_[layer].Get(), previewActors_[layer].Get()}) {
            actor->GetMapper()->SetLookupTable(lut);
            actor->GetMapper()->SetScalarRange(low, high);
            actor->GetMapper()->SetScalarVisibility(fits);
        }
    }
    legend_->SetLookupTable(lut);
    legend_->SetTitle(title.c_str());
    legend_->VisibilityOn();
    layerLegend_->VisibilityOff();
    byValues_ = true;
}

void SphereScene::colourByLayer() {
    for (int layer = 0; layer < 2; ++layer)
        for (vtkActor* actor : {pointActors_[layer].Get(), previewActors_[layer].Get()})
            actor->GetMapper()->SetScalarVisibility(false);
    legend_->VisibilityOff();
    layerLegend_->SetVisibility(layerLegendShown_);
    byValues_ = false;
}

void SphereScene::showLayerLegend(bool show) {
    layerLegendShown_ = show;
    layerLegend_->SetVisibility(show && !byValues_);
}

std::string SphereScene::legendTitle() const {
    return byValues_ && legend_->GetTitle() ? legend_->GetTitle() : "";
}

void SphereScene::setLayerVisible(int layer, bool visible) {
    shown_[layer] = visible;
    sphere_->SetVisibility(shown_[kSphere]);
    axes_->SetVisibility(shown_[kSphere]);
    for (auto& label : axisLabels_)
        label->SetVisibility(shown_[kSphere]);
    showPoints();
}

void SphereScene::setCorrectedLabel(const std::string& label) {
    layerLegend_->SetInput(("orange: raw   blue: " + label).c_str());
}

std::string SphereScene::layerLegendText() const {
    return layerLegend_->GetInput() ? layerLegend_->GetInput() : "";
}

void SphereScene::setMoving(bool moving) {
    moving_ = moving;
    showPoints();
}

void SphereScene::showPoints() {
    for (int layer = 0; layer < 2; ++layer) {
        pointActors_[layer]->SetVisibility(shown_[layer] && !moving_);
        previewActors_[layer]->SetVisibility(shown_[layer] && moving_);
    }
}

void SphereScene::setWireframe(bool wireframe) {
    vtkProperty* p = sphere_->GetProperty();
    if (wireframe)
        p->SetRepresentationToWireframe();
    else
        p->SetRepresentationToSurface();
    p->SetOpacity(wireframe ? 0.35 : 0.18);
}

void SphereScene::resetCamera() {
    vtkCamera* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(3.2, 2.4, 2.0);
    camera->SetViewUp(0, 0, 1);
    renderer_->ResetCamera(-1.35, 1.35, -1.35, 1.35, -1.35, 1.35);
    camera->Dolly(1.5);  // ResetCamera leaves room for a bounding sphere of the box
    renderer_->ResetCameraClippingRange();
}

void SphereScene::viewAlong(int axis) {
    vtkCamera* camera = renderer_->GetActiveCamera();
    double position[3] = {0, 0, 0};
    position[axis] = 5;
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(position);
    camera->SetViewUp(0, axis == 2 ? 1 : 0, axis == 2 ? 0 : 1);
    renderer_->ResetCamera(-1.35, 1.35, -1.35, 1.35, -1.35, 1.35);
    camera->Dolly(1.5);
    renderer_->ResetCameraClippingRange();
}

void SphereScene::mark(int layer, int index) {
    if (index < 0 || index >= pointCount(layer)) {
        marker_->VisibilityOff();
        return;
    }
    marker_->SetPosition(point(layer, index).data());
    marker_->VisibilityOn();
}

std::array<double, 2> SphereScene::displayPosition(int layer, int i) const {
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystemToWorld();
    const std::array<double, 3> p = point(layer, i);
    c->SetValue(p[0], p[1], p[2]);
    const double* d = c->GetComputedDoubleDisplayValue(renderer_);
    return {d[0], d[1]};
}

int SphereScene::pick(double x, double y) const {
    vtkNew<vtkPointPicker> picker;
    picker->SetTolerance(0.008);
    if (!picker->Pick(x, y, 0, renderer_)) return -1;
    return static_cast<int>(picker->GetPointId());
}

}  // namespace accelcal::ui
