// SPDX-License-Identifier: GPL-3.0-or-later
#include "sphere_glyph.h"

#include <QAbstractProxyModel>
#include <QPainter>

#include <algorithm>
#include <cmath>

#include "study_model.h"

namespace accelcal::ui {

void SphereGlyphDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                                const QModelIndex& index) const {
    QStyledItemDelegate::paint(painter, option, index);  // background, selection
    // The entry from the study's model, through any proxy (the filter) in between.
    const QAbstractItemModel* at = index.model();
    const auto* study = qobject_cast<const StudyModel*>(at);
    while (!study && at) {
        const auto* proxy = qobject_cast<const QAbstractProxyModel*>(at);
        at = proxy ? proxy->sourceModel() : nullptr;
        study = qobject_cast<const StudyModel*>(at);
    }
    const int row = index.data(StudyModel::EntryRole).toInt();
    if (!study || row < 0 || row >= study->rowCount()) return;
    const StudyEntry& e = study->entry(row);

    const QRect r = option.rect.adjusted(4, 3, -4, -3);
    const double criterion = e.sphereCriterionG;
    const auto xOf = [&](double g) {
        return r.left() + (std::clamp(g, -1.0, 1.0) + 1) / 2 * r.width();
    };
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false);
    for (int a = 0; a < 3; ++a) {
        const double y = r.top() + (a + 0.5) * r.height() / 3.0;
        painter->setPen(QPen(QColor(0xb0, 0xb0, 0xb0), 1));
        painter->drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        for (double tick : {-criterion, criterion})
            painter->drawLine(QPointF(xOf(tick), y - 2), QPointF(xOf(tick), y + 2));
        const double lo = e.sphere[a].minG, hi = e.sphere[a].maxG;
        if (!std::isfinite(lo) || !std::isfinite(hi)) continue;
        const bool covered = lo < -criterion && hi > criterion;
        painter->setPen(QPen(covered ? QColor(0x2e, 0x8b, 0x3e) : QColor(0xe0, 0x80, 0x10), 3));
        painter->drawLine(QPointF(xOf(lo), y), QPointF(std::max(xOf(hi), xOf(lo) + 1), y));
    }
    painter->restore();
}

QSize SphereGlyphDelegate::sizeHint(const QStyleOptionViewItem& option,
                                    const QModelIndex& index) const {
    return QStyledItemDelegate::sizeHint(option, index).expandedTo(QSize(64, 18));
}

}  // namespace accelcal::ui
