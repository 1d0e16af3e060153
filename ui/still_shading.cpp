// SPDX-License-Identifier: GPL-3.0-or-later
#include "still_shading.h"

#include <QPainter>

#include <algorithm>

#include "session.h"
#include "time_chart_view.h"

namespace accelcal::ui {

StillShading::StillShading(const Session* session, const TimeChartView* view, QGraphicsItem* parent)
    : QGraphicsItem(parent), session_(session), view_(view) {
    // Among the chart's items: above the plot background (0) and shades (1), below the
    // grid (2) and the series (4). (Added to the scene instead, it would sort against
    // the whole chart and cover the traces.)
    setZValue(1.5);
}

QRectF StillShading::boundingRect() const {
    return area_;
}

void StillShading::setArea(const QRectF& area) {
    prepareGeometryChange();
    area_ = area;
}

std::vector<std::pair<qreal, qreal>> StillShading::bands() const {
    std::vector<std::pair<qreal, qreal>> out;
    if (!session_->hasRecording()) return out;
    const auto& windows = session_->features().windows;
    const auto& mask = session_->stillMask();
    const double windowS = session_->features().windowS;
    const double t0 = view_->timeAt(area_.left()), t1 = view_->timeAt(area_.right());
    auto first = std::lower_bound(windows.begin(), windows.end(), t0 - windowS,
                                  [](const Window& w, double t) { return w.startS < t; });
    for (auto it = first; it != windows.end() && it->startS < t1; ++it) {
        const std::size_t i = static_cast<std::size_t>(it - windows.begin());
        if (i >= mask.size() || !mask[i]) continue;
        const qreal x0 = std::max(area_.left(), view_->xAt(it->startS));
        const qreal x1 = std::min(area_.right(), view_->xAt(it->startS + windowS));
        if (x1 <= x0) continue;
        if (!out.empty() && x0 - out.back().second < 1.0)
            out.back().second = std::max(out.back().second, x1);
        else
            out.emplace_back(x0, x1);
    }
    return out;
}

void StillShading::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    // Opaque (the plot background is white): a solid fill is a memory fill, where a
    // translucent one is blended pixel by pixel, ten times slower over a week of bands.
    const QColor band(216, 238, 222);
    for (const auto& [x0, x1] : bands())
        painter->fillRect(QRectF(x0, area_.top(), std::max<qreal>(1.0, x1 - x0), area_.height()),
                          band);
    // The window the user picked (here or on the sphere), outlined.
    const int selected = session_->selectedWindow();
    if (selected >= 0 && session_->hasRecording()) {
        const Window& w = session_->features().windows[static_cast<std::size_t>(selected)];
        const qreal x0 = view_->xAt(w.startS),
                    x1 = view_->xAt(w.startS + session_->features().windowS);
        if (x1 >= area_.left() && x0 <= area_.right()) {
            painter->setPen(QPen(QColor(230, 140, 0), 2));
            painter->setBrush(QColor(250, 200, 60, 90));
            painter->drawRect(QRectF(std::max(x0, area_.left()), area_.top() + 1,
                                     std::max<qreal>(3.0, x1 - x0), area_.height() - 2));
        }
    }
}

}  // namespace accelcal::ui
