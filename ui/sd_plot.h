// SPDX-License-Identifier: GPL-3.0-or-later
// The threshold, visually: the largest SD of each window (log scale) against time,
// aligned with the acceleration plot, with the threshold as a horizontal line the user
// drags. Windows below the line (and within the guard) are still.
#pragma once

#include <QGraphicsLineItem>
#include <QLineSeries>
#include <QLogValueAxis>

#include "time_chart_view.h"

namespace accelcal::ui {

class SdPlot : public TimeChartView {
    Q_OBJECT
public:
    SdPlot(Session* session, ViewRange* range, QWidget* parent = nullptr);
    QLogValueAxis* valueAxis() const { return valueAxis_; }
    const QLineSeries* series() const { return sd_; }
    /// Viewport y of the threshold line.
    qreal thresholdY() const;

protected:
    void refresh() override;
    bool pressContent(QMouseEvent* event) override;
    bool moveContent(QMouseEvent* event) override;
    bool releaseContent(QMouseEvent* event) override;

private:
    void placeThreshold();
    double mgAt(qreal y) const;

    QLineSeries* sd_;
    QGraphicsLineItem* threshold_;  // an item, not a series: moving it redraws nothing else
    QLogValueAxis* valueAxis_;
    bool dragging_ = false;
};

}  // namespace accelcal::ui
