// SPDX-License-Identifier: GPL-3.0-or-later
// The one-page calibration report, as an image (1600 x 1200) a researcher can paste into
// a lab notebook or a supplement: the recording and its device, acceleration against
// time with the still windows shaded, the window-SD histogram with the threshold, the
// still means on the unit sphere before and after calibration (VTK, offscreen), the
// coefficients with standard errors, the errors and the QC verdict. The desktop
// application and the command line draw it with the same code, with no screen needed.
#pragma once

#include <QImage>
#include <QString>

#include <map>
#include <string>

#include "accelcal/file_calibration.h"

namespace accelcal::ui {

struct Report {
    QImage image;
    /// The figures as printed ("offset_x", "error_after_mg", "verdict", ...); also in
    /// the PNG as text chunks, so a script (or a test) can read what the image says.
    std::map<QString, QString> figures;
};

/// Draws the report of a calibration: its result as it stands (fitted, given or
/// refused). Needs a QGuiApplication (the offscreen platform will do).
Report renderReport(const FileCalibration& calibration);

/// Renders the report and writes it to path as PNG, atomically. Throws Error naming path.
void writeReportPng(const FileCalibration& calibration, const std::string& path);

}  // namespace accelcal::ui
