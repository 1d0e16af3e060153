// SPDX-License-Identifier: GPL-3.0-or-later
// The histogram of window SDs (log-spaced bins, complete windows only) with the
// threshold as a vertical line that can be dragged too: the still sensor's noise floor
// shows as a peak, and the threshold belongs just above it.
#pragma once

#include <QAreaSeries>
#include <QChartView>
#include <QGraphicsLineItem>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>

#include <vector>

#include "session.h"
#include "window_sd.h"

namespace accelcal::ui {

class SdHistogram : public QChartView {
    Q_OBJECT
public:
    explicit SdHistogram(Session* session, QWidget* parent = nullptr);
    const std::vector<int>& counts() const { return counts_; }
    /// Viewport x of the threshold line.
    qreal thresholdX() const;
    static constexpr int kBins = kSdHistogramBins;
    /// The lower edge of bin b, in mg (log-spaced between the SD axis limits).
    static double binEdgeMg(int b);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void rebuild();
    void placeThreshold();

    Session* session_;
    QLineSeries* outline_;
    QAreaSeries* area_;
    QGraphicsLineItem* threshold_;  // an item, not a series: moving it redraws nothing else
    QLogValueAxis* xAxis_;
    QValueAxis* yAxis_;
    std::vector<int> counts_;
    bool dragging_ = false;
};

}  // namespace accelcal::ui
