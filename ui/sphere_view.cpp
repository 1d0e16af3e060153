// SPDX-License-Identifier: GPL-3.0-or-later
#include "sphere_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "session.h"
#include "sphere_scene.h"
#include "vtk_view.h"

namespace accelcal::ui {

SphereView::SphereView(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // Two rows: what is drawn; how it is coloured and looked at. One row needs 600 px.
    auto* bar = new QHBoxLayout;
    auto* bar2 = new QHBoxLayout;
    const char* layerNames[3] = {"raw", "corrected", "sphere"};
    const char* layerTips[3] = {
        "Still-window means before calibration (orange)", "The same means calibrated (blue)",
        "The unit sphere, its axes and the ±0.3 g circles of the coverage test"};
    for (int layer = 0; layer < 3; ++layer) {
        auto* box = new QCheckBox(tr(layerNames[layer]));
        box->setChecked(true);
        box->setToolTip(tr(layerTips[layer]));
        connect(box, &QCheckBox::toggled, this,
                [this, layer](bool on) { setLayerVisible(layer, on); });
        bar->addWidget(box);
    }
    auto* wire = new QCheckBox(tr("wireframe"));
    wire->setToolTip(tr("Draw the sphere as a wireframe instead of a translucent surface"));
    connect(wire, &QCheckBox::toggled, this, &SphereView::setWireframe);
    bar->addWidget(wire);
    colouringBox_ = new QComboBox;
    colouringBox_->addItems(
        {tr("by layer"), tr("by temperature"), tr("by residual"), tr("by time")});
    colouringBox_->setToolTip(
        tr("Colour the points by layer, by their window's temperature, by their distance from "
           "the sphere (||v|| - 1, mg) or by time"));
    connect(colouringBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setColouring(Colouring(i)); });
    bar->addStretch();
    bar2->addWidget(colouringBox_);
    auto* exaggerate = new QCheckBox(tr("residuals ×20"));
    exaggerate->setToolTip(
        tr("Draw each point at 1 + 20 × (||v|| − 1) from the centre: the distances from the sphere "
           "twenty times larger, so that a few mg of miscalibration show"));
    connect(exaggerate, &QCheckBox::toggled, this,
            [this](bool on) { setResidualScale(on ? 20 : 1); });
    bar2->addWidget(exaggerate);
    bar2->addStretch();
    for (int axis = 0; axis < 3; ++axis) {
        auto* b = new QToolButton;
        b->setText(QString("+%1").arg(QChar('x' + axis)));
        b->setToolTip(tr("Look along the %1 axis").arg(QChar('x' + axis)));
        connect(b, &QToolButton::clicked, this, [this, axis] { viewAlong(axis); });
        bar2->addWidget(b);
    }
    auto* reset = new QToolButton;
    reset->setText(tr("Reset"));
    reset->setToolTip(tr("Reset the camera"));
    connect(reset, &QToolButton::clicked, this, &SphereView::resetCamera);
    bar2->addWidget(reset);
    layout->addLayout(bar);
    layout->addLayout(bar2);
    view_ = new VtkView;
    view_->setMinimumSize(300, 260);
    if (!view_->renderer()) {  // no OpenGL here: say so, and stop
        layout->addWidget(view_, 1);
        hint_ = new QLabel(view_->unavailable());
        layout->addWidget(hint_);
        return;
    }
    view_->setToolTip(
        tr("Drag: rotate. Shift+drag or middle-drag: pan. Wheel or right-drag: zoom. Click a "
           "point: show "
           "its window in the time plots."));
    layout->addWidget(view_, 1);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    layout->addWidget(hint_);
    scene_ = std::make_unique<SphereScene>(view_->renderer(), session_->sphereCriterionG());
    connect(view_, &VtkView::clicked, this, &SphereView::pick);
    connect(view_, &VtkView::interactionChanged, this, [this](bool moving) {
        scene_->setMoving(moving);
        view_->requestRender();
    });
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

SphereView::~SphereView() = default;

void SphereView::scheduleRebuild() {
    if (!rebuildTimer_->isActive()) rebuildTimer_->start();
}

void SphereView::rebuild() {
    rebuildTimer_->stop();
    windows_.clear();
    std::vector<std::array<double, 3>> raw, corrected;
    const auto recording = session_->recording();
    const std::optional<Coefficients> c = session_->shown();
    // At 1 + k (||v|| - 1) along its direction: the residual k times larger.
    const auto placed = [this](std::array<double, 3> v) {
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (residualScale_ == 1 || !(n > 0)) return v;
        const double r = std::max(0.0, 1 + residualScale_ * (n - 1));
        for (double& x : v)
            x *= r / n;
        return v;
    };
    if (recording) {
        const auto& w = session_->features().windows;
        for (std::size_t i : session_->still().windows) {
            const Window& win = w[i];
            windows_.push_back(static_cast<int>(i));
            raw.push_back(placed(win.meanG));
            if (c) {
                std::array<double, 3> v{};
                for (int a = 0; a < 3; ++a)
                    v[a] = c->apply(a, win.meanG[a], win.meanTemperatureC);
                corrected.push_back(placed(v));
            }
        }
    }
    // What the blue points are: applied, or only shown.
    std::string blue = session_->shownLabel().toStdString();
    if (residualScale_ != 1)
        blue += "; distances from the sphere ×" + std::to_string(static_cast<int>(residualScale_));
    scene_->setCorrectedLabel(blue);
    scene_->setPoints(SphereScene::kRaw, raw);
    scene_->setPoints(SphereScene::kCorrected, corrected);
    applyColours();
    markSelection();
    const auto& r = session_->result();
    if (!recording)
        hint_->setText(tr("Open a recording to see its still windows on the sphere."));
    else if (!c)
        hint_->setText(
            tr("%1 still windows. Calibrate (F5) to see them corrected.").arg(windows_.size()));
    else if (r && session_->source() != Session::Source::Given && session_->resultStale())
        hint_->setText(
            tr("The corrected points are from a fit with other settings: calibrate again (F5)."));
    else
        hint_->setText(tr("%1 still windows.").arg(windows_.size()));
    view_->requestRender();
}

void SphereView::applyColours() {
    if (colouring_ == Colouring::Layer) return scene_->colourByLayer();
    const auto& w = session_->features().windows;
    std::array<std::vector<float>, 2> values;
    for (int layer = 0; layer < 2; ++layer) {
        const int n = scene_->pointCount(layer);
        for (int i = 0; i < n; ++i) {
            const Window& win = w[static_cast<std::size_t>(windows_[static_cast<std::size_t>(i)])];
            double v = 0;
            if (colouring_ == Colouring::Temperature) {
                v = win.meanTemperatureC;
            } else if (colouring_ == Colouring::Residual) {
                const std::array<double, 3> p = scene_->point(layer, i);
                v = (std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1) * 1000;
            } else {
                v = (win.startS - session_->features().timeline.firstS) / 3600;
            }
            values[layer].push_back(static_cast<float>(std::isfinite(v) ? v : 0));
        }
    }
    if (colouring_ == Colouring::Residual) {
        // Blue inside the sphere, red outside.
        scene_->colourByValues(values, -20, 20, 0.66, 0.0, tr("||v|| - 1 (mg)").toStdString());
    } else if (colouring_ == Colouring::Temperature) {
        double lo = 1e9, hi = -1e9;
        for (int i : windows_) {
            const double t = w[static_cast<std::size_t>(i)].meanTemperatureC;
            if (std::isfinite(t)) lo = std::min(lo, t), hi = std::max(hi, t);
        }
        if (lo > hi) lo = hi = 0;
        scene_->colourByValues(values, lo, hi, 0.66, 0.0, tr("temperature (°C)").toStdString());
    } else {
        const double hours = std::max(1.0, session_->features().timeline.durationS() / 3600);
        scene_->colourByValues(values, 0, hours, 0.8, 0.1, tr("time (h from start)").toStdString());
    }
}

QString SphereView::layerLegend() const {
    return scene_ ? QString::fromStdString(scene_->layerLegendText()) : QString();
}

void SphereView::setResidualScale(double factor) {
    residualScale_ = factor;
    if (scene_) rebuild();
}

QString SphereView::legendTitle() const {
    return scene_ ? QString::fromStdString(scene_->legendTitle()) : QString();
}

void SphereView::setColouring(Colouring colouring) {
    colouring_ = colouring;
    if (colouringBox_->currentIndex() != static_cast<int>(colouring))
        colouringBox_->setCurrentIndex(static_cast<int>(colouring));
    if (!scene_) return;  // no 3D view on this machine
    applyColours();
    view_->requestRender();
}

void SphereView::setLayerVisible(int layer, bool visible) {
    if (!scene_) return;
    scene_->setLayerVisible(layer, visible);
    markSelection();
}

bool SphereView::layerVisible(int layer) const {
    return scene_ && scene_->layerVisible(layer);
}

void SphereView::setWireframe(bool wireframe) {
    if (!scene_) return;
    scene_->setWireframe(wireframe);
    view_->requestRender();
}

void SphereView::resetCamera() {
    if (!scene_) return;
    scene_->resetCamera();
    view_->requestRender();
}

void SphereView::viewAlong(int axis) {
    if (!scene_) return;
    scene_->viewAlong(axis);
    view_->requestRender();
}

int SphereView::pointCount(int layer) const {
    return scene_ ? scene_->pointCount(layer) : 0;
}

QPoint SphereView::screenPosition(int layer, int i) const {
    const std::array<double, 2> d = scene_->displayPosition(layer, i);
    const double dpr = view_->devicePixelRatioF();
    return QPoint(static_cast<int>(std::lround(d[0] / dpr)),
                  view_->height() - static_cast<int>(std::lround(d[1] / dpr)));
}

void SphereView::pick(QPoint at) {
    const double dpr = view_->devicePixelRatioF();
    const int id = scene_->pick(at.x() * dpr, (view_->height() - at.y()) * dpr);
    if (id < 0 || id >= static_cast<int>(windows_.size())) return;
    const int window = windows_[static_cast<std::size_t>(id)];
    session_->selectWindow(window);
    emit windowPicked(window);
}

void SphereView::markSelection() {
    const auto it = std::find(windows_.begin(), windows_.end(), session_->selectedWindow());
    const int layer =
        pointCount(SphereScene::kCorrected) > 0 && scene_->layerVisible(SphereScene::kCorrected)
            ? SphereScene::kCorrected
            : SphereScene::kRaw;
    scene_->mark(layer, it == windows_.end() ? -1 : static_cast<int>(it - windows_.begin()));
    view_->requestRender();
}

}  // namespace accelcal::ui
