// SPDX-License-Identifier: GPL-3.0-or-later
// Stretches drawn over the traces of a time plot:
//  * the gaps of a recording (steps between samples longer than two sample periods), as
//    hatched grey bands: a 10-hour gap must not look like 10 hours of flat, still data,
//    which is what a line joining its two ends draws;
//  * the stretches excluded by hand (Ctrl+drag), hatched red, the traces showing through.
#pragma once

#include <QGraphicsItem>

namespace accelcal::ui {

class Session;
class TimeChartView;

class OverlayBands : public QGraphicsItem {
public:
    enum class Kind { Gap, Exclusion };

    OverlayBands(Kind kind, const Session* session, const TimeChartView* view,
                 QGraphicsItem* parent);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
    void setArea(const QRectF& area);
    /// The stretches in view, as x ranges in chart coordinates (at least a pixel wide).
    std::vector<std::pair<qreal, qreal>> bands() const;

    /// A gap's fill (exclusions are a hatch only).
    static QColor gapColour() { return QColor(236, 236, 236); }
    static QColor exclusionColour() { return QColor(200, 40, 40); }

private:
    Kind kind_;
    const Session* session_;
    const TimeChartView* view_;
    QRectF area_;
};

}  // namespace accelcal::ui
