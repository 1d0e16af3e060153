// SPDX-License-Identifier: GPL-3.0-or-later
// Shades the still windows behind a time plot: consecutive still windows become one
// band, and bands narrower than a pixel merge, so a week of windows paints quickly.
#pragma once

#include <QGraphicsItem>

namespace accelcal::ui {

class Session;
class TimeChartView;

class StillShading : public QGraphicsItem {
public:
    /// parent: the chart, so that the shading sorts among its items: under the grid
    /// and the traces, which stay visible inside still stretches.
    StillShading(const Session* session, const TimeChartView* view, QGraphicsItem* parent);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
    /// Bands [x0, x1) in viewport pixels for the visible range (also for tests).
    std::vector<std::pair<qreal, qreal>> bands() const;
    void setArea(const QRectF& area);

private:
    const Session* session_;
    const TimeChartView* view_;
    QRectF area_;
};

}  // namespace accelcal::ui
