// SPDX-License-Identifier: GPL-3.0-or-later
#include "gap_bands.h"

#include <QPainter>

#include <algorithm>

#include "session.h"
#include "time_chart_view.h"

namespace accelcal::ui {

GapBands::GapBands(const Session* session, const TimeChartView* view, QGraphicsItem* parent)
    : QGraphicsItem(parent), session_(session), view_(view) {
    setZValue(6);  // over the series (4-5), under the threshold line and the tracker
}

QRectF GapBands::boundingRect() const { return area_; }

void GapBands::setArea(const QRectF& area) {
    prepareGeometryChange();
    area_ = area;
}

std::vector<std::pair<qreal, qreal>> GapBands::bands() const {
    std::vector<std::pair<qreal, qreal>> out;
    if (!session_->hasRecording()) return out;
    const double t0 = view_->timeAt(area_.left()), t1 = view_->timeAt(area_.right());
    const double periodS = 1 / session_->features().timeline.nominalRateHz;
    for (const Gap& g : session_->features().timeline.gaps) {
        // From the sample before the gap to the sample after it, less a sample either side.
        const double from = g.startS + periodS, to = g.startS + g.durationS - periodS;
        if (to < t0 || from > t1) continue;
        const qreal x0 = std::max(area_.left(), view_->xAt(from)), x1 = std::min(area_.right(), view_->xAt(to));
        if (x1 - x0 < 1) continue;  // too short to see at this zoom
        out.emplace_back(x0, x1);
    }
    return out;
}

void GapBands::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    for (const auto& [x0, x1] : bands()) {
        const QRectF r(x0, area_.top(), x1 - x0, area_.height());
        painter->fillRect(r, colour());
        painter->fillRect(r, QBrush(QColor(200, 200, 200), Qt::BDiagPattern));
        if (r.width() > 40) {
            painter->setPen(QColor(120, 120, 120));
            painter->drawText(r, Qt::AlignCenter, QObject::tr("gap"));
        }
    }
}

}  // namespace accelcal::ui
