// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration model, in GGIR's convention (docs/method.md 4; other forms:
// docs/coefficients.md):
//     cal = (raw + offset) * scale + (T - Tref) * temperatureCoefficient
// per axis, with T the temperature in °C and Tref the mean temperature of the still
// windows the fit used.
#pragma once

#include <array>
#include <limits>

namespace accelcal {

struct Coefficients {
    std::array<double, 3> offsetG{0, 0, 0};
    std::array<double, 3> scale{1, 1, 1};
    std::array<double, 3> temperatureCoefficientGPerC{0, 0, 0};
    /// NaN when the model has no temperature term.
    double referenceTemperatureC = std::numeric_limits<double>::quiet_NaN();

    bool usesTemperature() const;
    /// Calibrated value of one axis; temperatureC is ignored without a temperature term.
    double apply(int axis, double rawG, double temperatureC) const;
    bool isIdentity() const;
};

/// The same model in actipy/biobank form: cal = intercept + slope*raw + slopeT*T.
struct InterceptForm {
    std::array<double, 3> interceptG{0, 0, 0};
    std::array<double, 3> slope{1, 1, 1};
    std::array<double, 3> slopeTGPerC{0, 0, 0};
};

/// intercept = offset*scale - Tref*slopeT, slope = scale, slopeT = temperatureCoefficient.
InterceptForm toInterceptForm(const Coefficients& c);

}  // namespace accelcal
