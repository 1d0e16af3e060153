// SPDX-License-Identifier: GPL-3.0-or-later
#include "sd_histogram.h"

#include <QMouseEvent>

#include <algorithm>
#include <cmath>

#include "window_sd.h"

namespace accelcal::ui {

double SdHistogram::binEdgeMg(int b) {
    return sdBinEdgeMg(b);
}

SdHistogram::SdHistogram(Session* session, QWidget* parent)
    : QChartView(parent), session_(session) {
    chart()->legend()->hide();
    chart()->setMargins(QMargins(4, 4, 4, 4));
    xAxis_ = new QLogValueAxis;
    xAxis_->setBase(10);
    xAxis_->setRange(kSdAxisMinMg, kSdAxisMaxMg);
    xAxis_->setLabelFormat("%g");
    xAxis_->setTitleText(tr("window SD (mg)"));
    xAxis_->setMinorTickCount(8);
    yAxis_ = new QValueAxis;
    yAxis_->setLabelFormat("%d");
    yAxis_->setTitleText(tr("windows"));
    chart()->addAxis(xAxis_, Qt::AlignBottom);
    chart()->addAxis(yAxis_, Qt::AlignLeft);
    outline_ = new QLineSeries(this);  // an area series does not own its outline
    area_ = new QAreaSeries(outline_);
    area_->setBrush(QColor(70, 120, 180, 120));
    area_->setPen(QPen(QColor(40, 80, 140), 1));
    chart()->addSeries(area_);
    area_->attachAxis(xAxis_);
    area_->attachAxis(yAxis_);
    threshold_ = new QGraphicsLineItem;
    threshold_->setPen(QPen(QColor(220, 60, 20), 2));
    threshold_->setZValue(6);
    chart()->scene()->addItem(threshold_);
    connect(chart(), &QChart::plotAreaChanged, this, &SdHistogram::placeThreshold);
    setRenderHint(QPainter::Antialiasing);
    setToolTip(tr(
        "How many windows have each SD (the largest of x, y, z). The peak at a few mg is the still "
        "sensor's noise; drag the red line to just above it."));
    connect(session_, &Session::recordingChanged, this, &SdHistogram::rebuild);
    connect(session_, &Session::featuresChanged, this, &SdHistogram::rebuild);
    connect(session_, &Session::busyChanged, this, &SdHistogram::rebuild);  // a read starts
    connect(session_, &Session::previewed, this, &SdHistogram::rebuild);    // or fails
    connect(session_, &Session::selectionChanged, this, &SdHistogram::placeThreshold);
}

void SdHistogram::rebuild() {
    // While another file is read, nothing of the recording before.
    threshold_->setVisible(!session_->loadPreview());
    if (session_->loadPreview()) {
        counts_.clear();
        return outline_->clear();
    }
    counts_ = sdHistogram(session_->features());
    QList<QPointF> points;
    for (int b = 0; b < kBins; ++b) {
        points.append(QPointF(binEdgeMg(b), counts_[b]));
        points.append(QPointF(binEdgeMg(b + 1), counts_[b]));
    }
    outline_->replace(points);
    const int top = counts_.empty() ? 1 : *std::max_element(counts_.begin(), counts_.end());
    yAxis_->setRange(0, std::max(1.0, top * 1.1));
    yAxis_->applyNiceNumbers();
    placeThreshold();
}

void SdHistogram::placeThreshold() {
    const qreal x = thresholdX();
    threshold_->setLine(QLineF(x, chart()->plotArea().top(), x, chart()->plotArea().bottom()));
}

qreal SdHistogram::thresholdX() const {
    return chart()->mapToPosition(QPointF(session_->stillness().sdThresholdG * 1000, 0), area_).x();
}

void SdHistogram::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && std::fabs(event->pos().x() - thresholdX()) <= 6) {
        dragging_ = true;
        setCursor(Qt::SizeHorCursor);
        return;
    }
    QChartView::mousePressEvent(event);
}

void SdHistogram::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_) {
        const double mg = chart()->mapToValue(QPointF(event->pos()), area_).x();
        session_->setThresholdMg(std::round(mg * 10) / 10);  // the session keeps it in range
        return;
    }
    if (std::fabs(event->pos().x() - thresholdX()) <= 6)
        setCursor(Qt::SizeHorCursor);
    else
        unsetCursor();
    QChartView::mouseMoveEvent(event);
}

void SdHistogram::mouseReleaseEvent(QMouseEvent* event) {
    if (dragging_) {
        dragging_ = false;
        unsetCursor();
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

}  // namespace accelcal::ui
