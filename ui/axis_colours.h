// SPDX-License-Identifier: GPL-3.0-or-later
// x, y and z are drawn in one colour each wherever they appear (the time plot, the
// report, the device plot), so that a reader learns them once.
#pragma once

#include <QColor>

namespace accelcal::ui {

inline QColor axisColour(int axis) {
    static const QColor colours[3] = {QColor(214, 39, 40), QColor(44, 160, 44),
                                      QColor(31, 119, 180)};
    return colours[axis];
}

}  // namespace accelcal::ui
