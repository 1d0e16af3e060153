// SPDX-License-Identifier: GPL-3.0-or-later
// The gaps of a recording (steps between samples longer than two sample periods), drawn
// over the traces of a time plot as hatched grey bands: a 10-hour gap must not look
// like 10 hours of flat, still data, which is what a line joining its two ends draws.
#pragma once

#include <QGraphicsItem>

namespace accelcal::ui {

class Session;
class TimeChartView;

class GapBands : public QGraphicsItem {
public:
    GapBands(const Session* session, const TimeChartView* view, QGraphicsItem* parent);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
    void setArea(const QRectF& area);
    /// The gaps in view, as x ranges in chart coordinates (at least a pixel wide).
    std::vector<std::pair<qreal, qreal>> bands() const;

    static QColor colour() { return QColor(236, 236, 236); }

private:
    const Session* session_;
    const TimeChartView* view_;
    QRectF area_;
};

}  // namespace accelcal::ui
