// SPDX-License-Identifier: GPL-3.0-or-later
#include "overlay_bands.h"

#include <QPainter>

#include <algorithm>

#include "session.h"
#include "time_chart_view.h"

namespace accelcal::ui {

OverlayBands::OverlayBands(Kind kind, const Session* session, const TimeChartView* view,
                           QGraphicsItem* parent)
    : QGraphicsItem(parent), kind_(kind), session_(session), view_(view) {
    // Over the series (4-5), under the threshold line and the tracker.
    setZValue(kind == Kind::Gap ? 6 : 5.5);
}

QRectF OverlayBands::boundingRect() const {
    return area_;
}

void OverlayBands::setArea(const QRectF& area) {
    prepareGeometryChange();
    area_ = area;
}

std::vector<std::pair<qreal, qreal>> OverlayBands::bands() const {
    std::vector<std::pair<qreal, qreal>> out;
    if (!session_->hasRecording()) return out;
    std::vector<std::pair<double, double>> stretches;
    if (kind_ == Kind::Gap) {
        // From the sample before the gap to the sample after it, less a sample either side.
        const double periodS = 1 / session_->features().timeline.nominalRateHz;
        for (const Gap& g : session_->features().timeline.gaps)
            stretches.emplace_back(g.startS + periodS, g.startS + g.durationS - periodS);
    } else {
        for (const Exclusion& e : session_->exclusions())
            stretches.emplace_back(e.startS, e.endS);
    }
    const double t0 = view_->timeAt(area_.left()), t1 = view_->timeAt(area_.right());
    for (const auto& [from, to] : stretches) {
        if (to < t0 || from > t1) continue;
        const qreal x0 = std::max(area_.left(), view_->xAt(from)),
                    x1 = std::min(area_.right(), view_->xAt(to));
        if (x1 - x0 < 1) continue;  // too short to see at this zoom
        out.emplace_back(x0, x1);
    }
    return out;
}

void OverlayBands::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    for (const auto& [x0, x1] : bands()) {
        const QRectF r(x0, area_.top(), x1 - x0, area_.height());
        if (kind_ == Kind::Gap) {
            painter->fillRect(r, gapColour());
            painter->fillRect(r, QBrush(QColor(200, 200, 200), Qt::BDiagPattern));
        } else {
            painter->fillRect(r, QBrush(exclusionColour(), Qt::FDiagPattern));
            painter->setPen(QPen(exclusionColour(), 1));
            painter->drawLine(QLineF(r.topLeft(), r.bottomLeft()));
            painter->drawLine(QLineF(r.topRight(), r.bottomRight()));
        }
        if (r.width() > 60) {
            painter->setPen(kind_ == Kind::Gap ? QColor(120, 120, 120) : exclusionColour());
            painter->drawText(r.adjusted(0, 4, 0, 0), Qt::AlignHCenter | Qt::AlignTop,
                              kind_ == Kind::Gap ? QObject::tr("gap") : QObject::tr("excluded"));
        }
    }
}

}  // namespace accelcal::ui
