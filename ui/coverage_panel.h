// SPDX-License-Identifier: GPL-3.0-or-later
// Live counters as the threshold moves: still windows, hours of still data, and the
// sphere coverage per axis (the ±0.3 g test) with a pass/fail mark and what is missing.
#pragma once

#include <QLabel>
#include <QWidget>

#include <array>

#include "session.h"

namespace accelcal::ui {

class CoveragePanel : public QWidget {
    Q_OBJECT
public:
    explicit CoveragePanel(Session* session, QWidget* parent = nullptr);
    QString stillText() const { return still_->text(); }
    QString axisText(int axis) const { return axes_[axis]->text(); }
    QString verdictText() const { return verdict_->text(); }
    bool covered() const { return covered_; }

private:
    void update();
    Session* session_;
    QLabel* still_;
    QLabel* hours_;
    std::array<QLabel*, 3> axes_{};
    QLabel* verdict_;
    bool covered_ = false;
};

}  // namespace accelcal::ui
