// SPDX-License-Identifier: GPL-3.0-or-later
// A study on one page (1600 x 1200 PNG), for a methods section or a data-quality note:
// how many recordings were calibrated, refused or not calibrated (and changed by a
// person), the error before and after calibration as distributions, and the devices
// whose offsets moved most between their recordings. Drawn without a screen.
#pragma once

#include <QImage>
#include <QString>

#include <map>
#include <string>

#include "accelcal/study.h"

namespace accelcal::ui {

struct StudyOverview {
    QImage image;
    /// The figures as printed ("recordings", "calibrated", "median_error_after_mg",
    /// "largest_offset_change_mg", ...), also in the PNG as text chunks.
    std::map<QString, QString> figures;
};

StudyOverview renderStudyOverview(const Study& study);

/// Renders the overview and writes it to path as PNG, atomically. Throws Error naming path.
void writeStudyOverviewPng(const Study& study, const std::string& path);

}  // namespace accelcal::ui
