// SPDX-License-Identifier: GPL-3.0-or-later
#include "time_plot.h"

#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

#include "accelcal/datetime.h"
#include "axis_colours.h"

namespace accelcal::ui {

TimePlot::TimePlot(Session* session, ViewRange* range, QWidget* parent)
    : TimeChartView(session, range, parent) {
    const char* names[4] = {"x", "y", "z", "|a|"};
    const QColor colours[4] = {axisColour(0), axisColour(1), axisColour(2), QColor(90, 90, 90)};
    valueAxis_ = new QValueAxis;
    valueAxis_->setTitleText(tr("acceleration (g)"));
    valueAxis_->setLabelFormat("%.1f");
    chart()->addAxis(valueAxis_, Qt::AlignLeft);
    for (int c = 0; c < 4; ++c) {
        series_[c] = new QLineSeries;
        series_[c]->setName(names[c]);
        QPen pen(colours[c]);
        pen.setWidthF(1.0);
        series_[c]->setPen(pen);
        series_[c]->setUseOpenGL(false);
        chart()->addSeries(series_[c]);
        series_[c]->attachAxis(timeAxis());
        series_[c]->attachAxis(valueAxis_);
    }
    series_[3]->setVisible(false);
    chart()->legend()->show();
    chart()->legend()->setAlignment(Qt::AlignTop);
    chart()->legend()->setLabelColor(QColor(40, 40, 40));
    setTopRoomPx(30);  // the legend
    trackerLine_ = new QGraphicsLineItem;
    trackerLine_->setPen(QPen(QColor(0, 0, 0, 120), 1, Qt::DashLine));
    trackerLine_->setZValue(10);
    trackerLine_->hide();
    trackerText_ = new QGraphicsSimpleTextItem;
    trackerText_->setZValue(11);
    trackerText_->hide();
    chart()->scene()->addItem(trackerLine_);
    chart()->scene()->addItem(trackerText_);
    // cacheChartItems();
    connect(session_, &Session::recordingChanged, this, &TimePlot::refresh);
    connect(session_, &Session::previewed, this, &TimePlot::refresh);
}

void TimePlot::setMagnitudeVisible(bool visible) {
    magnitude_ = visible;
    series_[3]->setVisible(visible);
    refresh();
}

void TimePlot::refresh() {
    if (const auto preview = session_->loadPreview()) return drawPreview(preview->snapshot());
    endPreview();
    const auto recording = session_->recording();
    if (!recording) {
        for (QLineSeries* s : series_)
            s->clear();
        return;
    }
    const int columns = std::max(50, static_cast<int>(plotArea().width()));
    const Envelope e =
        recording->overview.query(recording->store, range_->startS(), range_->endS(), columns);
    float lo = 1e30f, hi = -1e30f;
    for (int c = 0; c < 4; ++c) {
        if (c == 3 && !magnitude_) {
            series_[c]->clear();
            continue;
        }
        setSeries(c, e.timeS, e.lo[c], e.hi[c], e.raw, lo, hi);
    }
    fitValueAxis(lo, hi);
}

// Channel c from columns of an envelope: each column's lo and hi at its time (lo alone
// for raw samples). A column with no range (of NaNs) is left out; [lo, hi] is widened
// to the rest.
void TimePlot::setSeries(int c, const std::vector<double>& timeS,
                         const std::vector<float>& columnLo, const std::vector<float>& columnHi,
                         bool raw, float& lo, float& hi) {
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(timeS.size() * (raw ? 1 : 2)));
    for (std::size_t k = 0; k < timeS.size(); ++k) {
        if (!(columnLo[k] <= columnHi[k])) continue;
        const double ms = timeS[k] * 1000;
        points.append(QPointF(ms, columnLo[k]));
        if (!raw) points.append(QPointF(ms, columnHi[k]));
        lo = std::min(lo, columnLo[k]);
        hi = std::max(hi, columnHi[k]);
    }
    series_[c]->replace(points);
}

// The recording being read, over the span it is expected to cover: x, y, z as far as
// read (the magnitude comes with the overview, once read).
void TimePlot::drawPreview(const LoadPreview::Snapshot& p) {
    trackerLine_->hide();
    trackerText_->hide();
    if (p.empty()) return;
    showPreviewSpan(p.firstS, std::max(p.expectedEndS, p.firstS + 1));  // (never an empty span)
    float lo = 1e30f, hi = -1e30f;
    for (int c = 0; c < 3; ++c)
        setSeries(c, p.timeS, p.lo[c], p.hi[c], false, lo, hi);
    series_[kMagnitude]->clear();
    fitValueAxis(lo, hi);
}

void TimePlot::fitValueAxis(float lo, float hi) {
    if (hi >= lo) {
        // A round step giving a tick every 50-100 px, and the range on whole steps.
        const double span = std::max(0.1, (hi - lo) * 1.1);
        const double wanted = span / std::max(2.0, plotArea().height() / 70);
        const double magnitude = std::pow(10, std::floor(std::log10(wanted)));
        double step = magnitude;
        for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
            if (m * magnitude >= wanted) {
                step = m * magnitude;
                break;
            }
        const double bottom = std::floor((lo - 0.05 * span) / step) * step,
                     top = std::ceil((hi + 0.05 * span) / step) * step;
        valueAxis_->setRange(bottom, top);
        valueAxis_->setTickCount(static_cast<int>(std::lround((top - bottom) / step)) + 1);
        valueAxis_->setLabelFormat(step < 0.1 ? "%.2f" : "%.1f");
    }
}

bool TimePlot::moveContent(QMouseEvent* event) {
    const auto recording = session_->recording();
    const QRectF a = plotArea();
    if (!recording || previewing() || !a.contains(event->pos())) {
        trackerLine_->hide();
        trackerText_->hide();
        return false;
    }
    // The sample nearest the cursor.
    const double t = timeAt(event->pos().x());
    const SampleStore& s = recording->store;
    std::size_t i = std::min(s.time().lowerBound(t), s.size() - 1);
    if (i > 0 && std::fabs(s.time().at(i - 1) - t) < std::fabs(s.time().at(i) - t)) --i;
    const double ts = s.time().at(i);
    trackerLine_->setLine(QLineF(xAt(ts), a.top(), xAt(ts), a.bottom()));
    trackerText_->setText(QString("%1   x %2   y %3   z %4 g")
                              .arg(QString::fromStdString(formatIsoDateTime(ts, 3)))
                              .arg(s.x()[i], 0, 'f', 3)
                              .arg(s.y()[i], 0, 'f', 3)
                              .arg(s.z()[i], 0, 'f', 3));
    trackerText_->setPos(a.left() + 6, a.top() + 4);
    trackerLine_->show();
    trackerText_->show();
    return false;
}

QString TimePlot::trackerText() const {
    return trackerText_->isVisible() ? trackerText_->text() : QString();
}

void TimePlot::leaveEvent(QEvent* event) {
    trackerLine_->hide();
    trackerText_->hide();
    TimeChartView::leaveEvent(event);
}

}  // namespace accelcal::ui
