#include "sphere_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkCamera.h>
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

#include "session.h"
#include "vtk_view.h"

namespace accelcal::ui {

namespace {

const double kRawColour[3] = {0.93, 0.49, 0.13};        // orange
const double kCorrectedColour[3] = {0.12, 0.40, 0.80};  // blue
const double kAxisColour[3][3] = {{0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {0.12, 0.47, 0.71}};
// While the camera moves each layer draws at most this many points: a software renderer
// takes about 1 µs a point, so a week's 60 000 windows a layer would rotate at 8 frames/s.
constexpr vtkIdType kPreviewPointsPerLayer = 8000;

// One vertex cell for every stride-th point.
vtkSmartPointer<vtkCellArray> everyNth(vtkIdType points, vtkIdType stride) {
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < points; i += stride) {
        verts->InsertNextCell(1);
        verts->InsertCellPoint(i);
    }
    return verts;
}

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

}  // namespace

SphereView::SphereView(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    const char* layerNames[3] = {"raw", "corrected", "sphere"};
    const char* layerTips[3] = {"Still-window means before calibration (orange)", "The same means calibrated (blue)",
                                "The unit sphere, its axes and the ±0.3 g circles of the coverage test"};
    for (int layer = 0; layer < 3; ++layer) {
        auto* box = new QCheckBox(tr(layerNames[layer]));
        box->setChecked(true);
        box->setToolTip(tr(layerTips[layer]));
        connect(box, &QCheckBox::toggled, this, [this, layer](bool on) { setLayerVisible(layer, on); });
        bar->addWidget(box);
    }
    auto* wire = new QCheckBox(tr("wireframe"));
    wire->setToolTip(tr("Draw the sphere as a wireframe instead of a translucent surface"));
    connect(wire, &QCheckBox::toggled, this, &SphereView::setWireframe);
    bar->addWidget(wire);
    colouringBox_ = new QComboBox;
    colouringBox_->addItems({tr("by layer"), tr("by temperature"), tr("by residual"), tr("by time")});
    colouringBox_->setToolTip(tr("Colour the points by layer, by their window's temperature, by their distance from "
                                 "the sphere (||v|| - 1, mg) or by time"));
    connect(colouringBox_, &QComboBox::currentIndexChanged, this, [this](int i) { setColouring(Colouring(i)); });
    bar->addWidget(colouringBox_);
    bar->addStretch();
    for (int axis = 0; axis < 3; ++axis) {
        auto* b = new QToolButton;
        b->setText(QString("+%1").arg(QChar('x' + axis)));
        b->setToolTip(tr("Look along the %1 axis").arg(QChar('x' + axis)));
        connect(b, &QToolButton::clicked, this, [this, axis] { viewAlong(axis); });
        bar->addWidget(b);
    }
    auto* reset = new QToolButton;
    reset->setText(tr("Reset"));
    reset->setToolTip(tr("Reset the camera"));
    connect(reset, &QToolButton::clicked, this, &SphereView::resetCamera);
    bar->addWidget(reset);
    layout->addLayout(bar);
    view_ = new VtkView;
    view_->setMinimumSize(320, 300);
    if (!view_->renderer()) {  // no OpenGL here: say so, and stop
        layout->addWidget(view_, 1);
        hint_ = new QLabel(view_->unavailable());
        layout->addWidget(hint_);
        return;
    }
    view_->setToolTip(tr("Drag: rotate. Shift+drag or middle-drag: pan. Wheel or right-drag: zoom. Click a point: show "
                         "its window in the time plots."));
    layout->addWidget(view_, 1);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    layout->addWidget(hint_);
    buildScene();
    connect(view_, &VtkView::clicked, this, &SphereView::pick);
    connect(view_, &VtkView::interactionChanged, this, &SphereView::showPoints);
    // Rebuilding and rendering tens of thousands of points takes a frame or two on a
    // software renderer: while the threshold is dragged, the sphere follows a little later.
    rebuildTimer_ = new QTimer(this);
    rebuildTimer_->setSingleShot(true);
    rebuildTimer_->setInterval(80);
    connect(rebuildTimer_, &QTimer::timeout, this, &SphereView::rebuild);
    connect(session_, &Session::selectionChanged, this, &SphereView::scheduleRebuild);
    connect(session_, &Session::calibrationChanged, this, &SphereView::rebuild);
    connect(session_, &Session::selectedWindowChanged, this, &SphereView::markSelection);
}

void SphereView::buildScene() {
    vtkRenderer* r = view_->renderer();
    r->SetBackground(1, 1, 1);
    auto source = vtkSmartPointer<vtkSphereSource>::New();
    source->SetRadius(1.0);
    source->SetThetaResolution(48);
    source->SetPhiResolution(24);
    source->Update();
    sphere_ = actorFor(source->GetOutput());
    sphere_->GetProperty()->SetColor(0.75, 0.78, 0.82);
    sphere_->GetProperty()->SetOpacity(0.18);
    sphere_->PickableOff();
    r->AddActor(sphere_);
    // Axes from -1.3 to +1.3 g, and the coverage circles at ±0.3 g of each axis.
    std::vector<std::vector<std::array<double, 3>>> polylines;
    std::vector<std::array<double, 3>> colours;
    const double c = session_->sphereCriterionG(), radius = std::sqrt(1 - c * c);
    for (int axis = 0; axis < 3; ++axis) {
        std::array<double, 3> a{0, 0, 0}, b{0, 0, 0};
        a[axis] = -1.3;
        b[axis] = 1.3;
        polylines.push_back({a, b});
        colours.push_back({kAxisColour[axis][0], kAxisColour[axis][1], kAxisColour[axis][2]});
        for (double side : {-c, c}) {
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
    for (int layer = 0; layer < 2; ++layer) {
        const double* colour = layer == 0 ? kRawColour : kCorrectedColour;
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

void SphereView::scheduleRebuild() {
    if (!rebuildTimer_->isActive()) rebuildTimer_->start();
}

void SphereView::rebuild() {
    rebuildTimer_->stop();
    windows_.clear();
    const auto recording = session_->recording();
    vtkNew<vtkPoints> raw, corrected;
    if (recording) {
        const auto& still = session_->still().windows;
        const auto& w = session_->features().windows;
        const std::optional<Coefficients> c = session_->shown();
        raw->SetNumberOfPoints(static_cast<vtkIdType>(still.size()));
        if (c) corrected->SetNumberOfPoints(static_cast<vtkIdType>(still.size()));
        for (std::size_t i = 0; i < still.size(); ++i) {
            const Window& win = w[still[i]];
            windows_.push_back(static_cast<int>(still[i]));
            raw->SetPoint(static_cast<vtkIdType>(i), win.meanG.data());
            if (c) {
                double v[3];
                for (int a = 0; a < 3; ++a) v[a] = c->apply(a, win.meanG[a], win.meanTemperatureC);
                corrected->SetPoint(static_cast<vtkIdType>(i), v);
            }
        }
    }
    vtkPoints* layers[2] = {raw, corrected};
    for (int layer = 0; layer < 2; ++layer) {
        const vtkIdType n = layers[layer]->GetNumberOfPoints();
        points_[layer]->SetPoints(layers[layer]);
        points_[layer]->SetVerts(everyNth(n, 1));
        previews_[layer]->SetPoints(layers[layer]);
        previews_[layer]->SetVerts(everyNth(n, (n + kPreviewPointsPerLayer - 1) / kPreviewPointsPerLayer));
    }
    applyColours();
    markSelection();
    const auto& r = session_->result();
    if (!recording) hint_->setText(tr("Open a recording to see its still windows on the sphere."));
    else if (!session_->shown()) hint_->setText(tr("%1 still windows. Calibrate (F5) to see them corrected.").arg(windows_.size()));
    else if (r && session_->source() != Session::Source::File && session_->resultStale())
        hint_->setText(tr("The corrected points are from a fit with other settings: calibrate again (F5)."));
    else hint_->setText(tr("%1 still windows.").arg(windows_.size()));
    view_->requestRender();
}

void SphereView::applyColours() {
    const auto& w = session_->features().windows;
    double lo = 0, hi = 1;
    QString title;
    for (int layer = 0; layer < 2; ++layer) {
        vtkPolyData* data = points_[layer];
        const vtkIdType n = data->GetNumberOfPoints();
        if (colouring_ == Colouring::Layer || n == 0) {
            data->GetPointData()->SetScalars(nullptr);
            previews_[layer]->GetPointData()->SetScalars(nullptr);
            continue;
        }
        vtkNew<vtkFloatArray> values;
        values->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i) {
            const Window& win = w[static_cast<std::size_t>(windows_[static_cast<std::size_t>(i)])];
            double v = 0;
            if (colouring_ == Colouring::Temperature) {
                v = win.meanTemperatureC;
            } else if (colouring_ == Colouring::Residual) {
                double p[3];
                data->GetPoint(i, p);
                v = (std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1) * 1000;
            } else {
                v = (win.startS - session_->features().timeline.firstS) / 3600;
            }
            values->SetValue(i, static_cast<float>(std::isfinite(v) ? v : 0));
        }
        data->GetPointData()->SetScalars(values);
        previews_[layer]->GetPointData()->SetScalars(values);
    }
    vtkNew<vtkLookupTable> lut;
    if (colouring_ == Colouring::Residual) {
        lo = -20;
        hi = 20;
        title = tr("||v|| - 1 (mg)");
        lut->SetHueRange(0.66, 0.0);  // blue, inside the sphere, to red, outside
    } else if (colouring_ == Colouring::Temperature) {
        title = tr("temperature (°C)");
        lo = 1e9;
        hi = -1e9;
        for (int i : windows_) {
            const double t = w[static_cast<std::size_t>(i)].meanTemperatureC;
            if (std::isfinite(t)) {
                lo = std::min(lo, t);
                hi = std::max(hi, t);
            }
        }
        if (lo > hi) lo = hi = 0;
        lut->SetHueRange(0.66, 0.0);
    } else if (colouring_ == Colouring::Time) {
        title = tr("time (h from start)");
        lo = 0;
        hi = std::max(1.0, session_->features().timeline.durationS() / 3600);
        lut->SetHueRange(0.8, 0.1);
    }
    if (hi <= lo) hi = lo + 1;
    lut->SetTableRange(lo, hi);
    lut->Build();
    for (int layer = 0; layer < 2; ++layer)
        for (vtkActor* actor : {pointActors_[layer].Get(), previewActors_[layer].Get()}) {
            vtkMapper* mapper = actor->GetMapper();
            mapper->SetLookupTable(lut);
            mapper->SetScalarRange(lo, hi);
            mapper->SetScalarVisibility(colouring_ != Colouring::Layer);
        }
    legend_->SetLookupTable(lut);
    legend_->SetTitle(title.toUtf8().constData());
    legend_->SetVisibility(colouring_ != Colouring::Layer);
    layerLegend_->SetVisibility(colouring_ == Colouring::Layer);
}

QString SphereView::legendTitle() const { return colouring_ == Colouring::Layer ? QString() : QString(legend_->GetTitle()); }

void SphereView::setColouring(Colouring colouring) {
    colouring_ = colouring;
    if (colouringBox_->currentIndex() != static_cast<int>(colouring)) colouringBox_->setCurrentIndex(static_cast<int>(colouring));
    if (!sphere_) return;
    applyColours();
    view_->requestRender();
}

void SphereView::setLayerVisible(int layer, bool visible) {
    layerShown_[layer] = visible;
    if (!sphere_) return;  // no 3D view on this machine
    sphere_->SetVisibility(layerShown_[2]);
    axes_->SetVisibility(layerShown_[2]);
    showPoints();
}

bool SphereView::layerVisible(int layer) const { return layerShown_[layer]; }

void SphereView::showPoints() {
    const bool moving = view_->interacting();
    for (int layer = 0; layer < 2; ++layer) {
        pointActors_[layer]->SetVisibility(layerShown_[layer] && !moving);
        previewActors_[layer]->SetVisibility(layerShown_[layer] && moving);
    }
    view_->requestRender();
}

void SphereView::setWireframe(bool wireframe) {
    if (!sphere_) return;  // no 3D view on this machine
    if (wireframe) {
        sphere_->GetProperty()->SetRepresentationToWireframe();
        sphere_->GetProperty()->SetOpacity(0.35);
    } else {
        sphere_->GetProperty()->SetRepresentationToSurface();
        sphere_->GetProperty()->SetOpacity(0.18);
    }
    view_->requestRender();
}

void SphereView::resetCamera() {
    if (!sphere_) return;  // no 3D view on this machine
    vtkCamera* camera = view_->renderer()->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(3.2, 2.4, 2.0);
    camera->SetViewUp(0, 0, 1);
    view_->renderer()->ResetCamera(-1.35, 1.35, -1.35, 1.35, -1.35, 1.35);
    camera->Dolly(1.5);  // ResetCamera leaves room for a bounding sphere of the box
    view_->renderer()->ResetCameraClippingRange();
    view_->requestRender();
}

void SphereView::viewAlong(int axis) {
    if (!sphere_) return;  // no 3D view on this machine
    vtkCamera* camera = view_->renderer()->GetActiveCamera();
    double position[3] = {0, 0, 0};
    position[axis] = 5;
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(position);
    camera->SetViewUp(0, axis == 2 ? 1 : 0, axis == 2 ? 0 : 1);
    view_->renderer()->ResetCamera(-1.35, 1.35, -1.35, 1.35, -1.35, 1.35);
    camera->Dolly(1.5);
    view_->renderer()->ResetCameraClippingRange();
    view_->requestRender();
}

int SphereView::pointCount(int layer) const {
    return points_[layer] ? static_cast<int>(points_[layer]->GetNumberOfPoints()) : 0;
}

QPoint SphereView::screenPosition(int layer, int i) const {
    double p[3];
    points_[layer]->GetPoint(i, p);
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystemToWorld();
    c->SetValue(p);
    const double* d = c->GetComputedDoubleDisplayValue(view_->renderer());
    const double dpr = view_->devicePixelRatioF();
    return QPoint(static_cast<int>(std::lround(d[0] / dpr)), view_->height() - static_cast<int>(std::lround(d[1] / dpr)));
}

void SphereView::pick(QPoint at) {
    const double dpr = view_->devicePixelRatioF();
    vtkNew<vtkPointPicker> picker;
    picker->SetTolerance(0.008);
    if (!picker->Pick(at.x() * dpr, (view_->height() - at.y()) * dpr, 0, view_->renderer())) return;
    const vtkIdType id = picker->GetPointId();
    if (id < 0 || id >= static_cast<vtkIdType>(windows_.size())) return;
    const int window = windows_[static_cast<std::size_t>(id)];
    session_->selectWindow(window);
    emit windowPicked(window);
}

void SphereView::markSelection() {
    const int selected = session_->selectedWindow();
    const auto it = std::find(windows_.begin(), windows_.end(), selected);
    if (selected < 0 || it == windows_.end()) {
        marker_->VisibilityOff();
    } else {
        const int layer = pointCount(1) > 0 && layerShown_[1] ? 1 : 0;
        double p[3];
        points_[layer]->GetPoint(it - windows_.begin(), p);
        marker_->SetPosition(p);
        marker_->VisibilityOn();
    }
    view_->requestRender();
}

}  // namespace accelcal::ui
