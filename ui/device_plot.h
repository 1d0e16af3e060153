// SPDX-License-Identifier: GPL-3.0-or-later
// One device's calibrations in a study, against time: each recording's offset (mg) and
// gain error (%) per axis at its start, with a 95 % bar (±1.96 standard errors), filled
// when the result applied them, hollow for a refused fit. A device that drifts, or was
// damaged between two recordings, shows as a step or a trend.
#pragma once

#include <QWidget>

#include <string>

#include "accelcal/study.h"

class QChart;
class QLabel;

namespace accelcal::ui {

class DevicePlot : public QWidget {
    Q_OBJECT
public:
    DevicePlot(const Study& study, const std::string& serial, QWidget* parent = nullptr);

    const std::string& serial() const { return serial_; }
    /// The recordings drawn (fitted ones of this serial with a start time) and those of
    /// the serial left out (nothing fitted, or no start).
    int drawn() const { return drawn_; }
    int leftOut() const { return leftOut_; }
    QChart* offsetChart() const { return offsets_; }
    QChart* gainChart() const { return gains_; }

private:
    std::string serial_;
    int drawn_ = 0, leftOut_ = 0;
    QChart* offsets_;
    QChart* gains_;
    QLabel* note_;
};

}  // namespace accelcal::ui
