// SPDX-License-Identifier: GPL-3.0-or-later
// Acceleration against time: x, y, z (and optionally the vector magnitude) from the
// overview pyramid, two points per pixel column so every spike shows, down to the
// single samples when zoomed in; a tracker gives the time and values under the mouse.
#pragma once

#include <QLineSeries>
#include <QValueAxis>

#include <array>

#include "time_chart_view.h"

class QGraphicsLineItem;
class QGraphicsSimpleTextItem;

namespace accelcal::ui {

class TimePlot : public TimeChartView {
    Q_OBJECT
public:
    TimePlot(Session* session, ViewRange* range, QWidget* parent = nullptr);
    void setMagnitudeVisible(bool visible);
    QLineSeries* series(int channel) const { return series_[channel]; }
    QValueAxis* valueAxis() const { return valueAxis_; }
    /// The tracker's text (time and values under the mouse), "" when hidden.
    QString trackerText() const;

protected:
    void refresh() override;
    bool moveContent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void drawPreview(const LoadPreview::Snapshot& preview);
    void setSeries(int channel, const std::vector<double>& timeS,
                   const std::vector<float>& columnLo, const std::vector<float>& columnHi, bool raw,
                   float& lo, float& hi);
    /// A value axis on round steps around [lo, hi] (g).
    void fitValueAxis(float lo, float hi);

    std::array<QLineSeries*, 4> series_{};
    QValueAxis* valueAxis_;
    QGraphicsLineItem* trackerLine_;
    QGraphicsSimpleTextItem* trackerText_;
    bool magnitude_ = false;
};

}  // namespace accelcal::ui
