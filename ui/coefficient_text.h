// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration figures as text, the same in the results panel and the report: the
// coefficient table's cells (with standard errors when the fit gave them) and the
// summary lines.
#pragma once

#include <QString>
#include <QStringList>

#include "accelcal/calibration.h"

namespace accelcal::ui {

enum class CoefficientRow { Offset, Scale, TemperatureSlope, Intercept };
constexpr int kCoefficientRows = 4;

/// "offset (g)", "scale", "temp. slope (g/°C)", "intercept (g)".
QString coefficientRowName(CoefficientRow row);
/// One cell: the value (5 or 6 decimals) and "± SE" when known; "–" without coefficients.
QString coefficientCell(const CalibrationResult& result, CoefficientRow row, int axis);
/// A number with decimals, "–" when not finite.
QString decimalText(double value, int decimals);
/// "up to 1.2 mg", "undetermined" or "not known": the calibration uncertainty.
QString uncertaintyText(const CalibrationResult& result);
/// Error before and after, ||v|| mean and SD before and after, the uncertainty with the
/// still windows and their distinct orientations, iterations, reference temperature.
QStringList summaryLines(const CalibrationResult& result);

}  // namespace accelcal::ui
