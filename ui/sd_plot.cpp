// SPDX-License-Identifier: GPL-3.0-or-later
#include "sd_plot.h"

#include <QMouseEvent>

#include <algorithm>
#include <cmath>

#include "window_sd.h"

namespace accelcal::ui {

namespace {
constexpr qreal kGrabPixels = 6;
}

SdPlot::SdPlot(Session* session, ViewRange* range, QWidget* parent)
    : TimeChartView(session, range, parent) {
    valueAxis_ = new QLogValueAxis;
    valueAxis_->setBase(10);
    valueAxis_->setRange(kSdAxisMinMg, kSdAxisMaxMg);
    valueAxis_->setLabelFormat("%g");
    valueAxis_->setTitleText(tr("window SD (mg)"));
    valueAxis_->setMinorTickCount(8);
    chart()->addAxis(valueAxis_, Qt::AlignLeft);
    sd_ = new QLineSeries;
    sd_->setName(tr("largest SD of x, y, z"));
    sd_->setPen(QPen(QColor(70, 70, 70), 1));
    chart()->addSeries(sd_);
    sd_->attachAxis(timeAxis());
    sd_->attachAxis(valueAxis_);
    threshold_ = new QGraphicsLineItem;
    threshold_->setPen(QPen(QColor(220, 60, 20), 2));
    threshold_->setZValue(6);
    chart()->scene()->addItem(threshold_);
    setMinimumHeight(170);
    setToolTip(tr("Each window's largest SD of x, y and z. Drag the red line to set the stillness "
                  "threshold: "
                  "windows below it count as still.\n") +
               toolTip());
    // cacheChartItems();
    connect(session_, &Session::recordingChanged, this, &SdPlot::refresh);
    connect(session_, &Session::featuresChanged, this, &SdPlot::refresh);
    connect(session_, &Session::busyChanged, this, &SdPlot::refresh);  // a read starts
    connect(session_, &Session::previewed, this, &SdPlot::refresh);    // or fails
    connect(session_, &Session::selectionChanged, this, &SdPlot::placeThreshold);
    connect(chart(), &QChart::plotAreaChanged, this, &SdPlot::placeThreshold);
}

void SdPlot::refresh() {
    // While another file is read, nothing of the recording before: these are its windows.
    threshold_->setVisible(!session_->loadPreview());
    if (session_->loadPreview()) return sd_->clear();
    if (!session_->hasRecording()) return;
    const auto& windows = session_->features().windows;
    const double t0 = range_->startS(), t1 = range_->endS();
    const int columns = std::max(50, static_cast<int>(plotArea().width()));
    const double perColumn = (t1 - t0) / columns;
    auto it = std::lower_bound(windows.begin(), windows.end(), t0 - session_->features().windowS,
                               [](const Window& w, double t) { return w.startS < t; });
    QList<QPointF> points;
    // Per pixel column, the smallest and largest SD of its windows; windows wider than a
    // column are drawn as they are.
    int column = -1;
    double lo = 0, hi = 0, columnTime = 0;
    auto flush = [&] {
        if (column < 0) return;
        points.append(QPointF(columnTime * 1000, lo));
        if (hi != lo) points.append(QPointF(columnTime * 1000, hi));
    };
    for (; it != windows.end() && it->startS < t1; ++it) {
        const double mg = std::clamp(largestSdMg(*it), kSdAxisMinMg, kSdAxisMaxMg);
        const double mid = it->startS + session_->features().windowS / 2;
        const int c = static_cast<int>(std::floor((mid - t0) / perColumn));
        if (c != column || perColumn < session_->features().windowS) {
            flush();
            column = c;
            lo = hi = mg;
            columnTime =
                perColumn < session_->features().windowS ? mid : t0 + (c + 0.5) * perColumn;
        } else {
            lo = std::min(lo, mg);
            hi = std::max(hi, mg);
        }
    }
    flush();
    sd_->replace(points);
    placeThreshold();
}

void SdPlot::placeThreshold() {
    const qreal y = thresholdY();
    threshold_->setLine(QLineF(plotArea().left(), y, plotArea().right(), y));
}

qreal SdPlot::thresholdY() const {
    const double mg = session_->stillness().sdThresholdG * 1000;
    return chart()->mapToPosition(QPointF(range_->startS() * 1000, mg), sd_).y();
}

double SdPlot::mgAt(qreal y) const {
    const double mg = chart()->mapToValue(QPointF(plotArea().left(), y), sd_).y();
    return std::clamp(mg, kSdAxisMinMg, 1000.0);
}

bool SdPlot::pressContent(QMouseEvent* event) {
    if (std::fabs(event->pos().y() - thresholdY()) > kGrabPixels ||
        !plotArea().contains(event->pos()))
        return false;
    dragging_ = true;
    setCursor(Qt::SizeVerCursor);
    return true;
}

bool SdPlot::moveContent(QMouseEvent* event) {
    if (dragging_) {
        session_->setThresholdMg(std::round(mgAt(event->pos().y()) * 10) / 10);  // to 0.1 mg
        return true;
    }
    // Hovering: show that the line can be grabbed.
    if (std::fabs(event->pos().y() - thresholdY()) <= kGrabPixels &&
        plotArea().contains(event->pos()))
        setCursor(Qt::SizeVerCursor);
    else
        unsetCursor();
    return false;
}

bool SdPlot::releaseContent(QMouseEvent* event) {
    if (!dragging_) return false;
    moveContent(event);
    dragging_ = false;
    unsetCursor();
    return true;
}

}  // namespace accelcal::ui
