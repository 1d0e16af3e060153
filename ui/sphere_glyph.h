// SPDX-License-Identifier: GPL-3.0-or-later
// The study table's sphere-coverage glyph: per axis (x, y, z, top to bottom) a line
// from -1 to +1 g, the range of the still means drawn thick over it, and ticks at the
// sphere test's ±criterion. Green when both sides pass it, orange when not.
#pragma once

#include <QStyledItemDelegate>

namespace accelcal::ui {

class SphereGlyphDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

}  // namespace accelcal::ui
