// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/coefficients.h"

#include <cmath>

namespace accelcal {

bool Coefficients::usesTemperature() const {
    if (std::isnan(referenceTemperatureC)) return false;
    for (double k : temperatureCoefficientGPerC)
        if (k != 0) return true;
    return false;
}

double Coefficients::apply(int axis, double rawG, double temperatureC) const {
    double cal = (rawG + offsetG[axis]) * scale[axis];
    if (usesTemperature())
        cal += (temperatureC - referenceTemperatureC) * temperatureCoefficientGPerC[axis];
    return cal;
}

bool Coefficients::isIdentity() const {
    for (int a = 0; a < 3; ++a)
        if (offsetG[a] != 0 || scale[a] != 1) return false;
    return !usesTemperature();
}

InterceptForm toInterceptForm(const Coefficients& c) {
    InterceptForm f;
    const double tref = c.usesTemperature() ? c.referenceTemperatureC : 0.0;
    for (int a = 0; a < 3; ++a) {
        const double k = c.usesTemperature() ? c.temperatureCoefficientGPerC[a] : 0.0;
        f.interceptG[a] = c.offsetG[a] * c.scale[a] - tref * k;
        f.slope[a] = c.scale[a];
        f.slopeTGPerC[a] = k;
    }
    return f;
}

}  // namespace accelcal
