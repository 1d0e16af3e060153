// SPDX-License-Identifier: GPL-3.0-or-later
// GGIR's fit (Zhou Fang's code in g.calibrate.R), one small function per step so the
// quirks that decide where it stops are visible: the residual "res" uses the weights
// from before the update and is divided by both n and the sum of the weights.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fits.h"

namespace accelcal::fit {
namespace {

struct LineFit {
    double intercept = 0, slope = 1, temperatureSlope = 0;
};

// Weighted least squares of y on [1, x, t] (or [1, x] without t), solved on centred
// sums: well conditioned whatever the temperature's level.
LineFit weightedFit(const std::vector<double>& y, const std::vector<double>& x,
                    const std::vector<double>* t, const std::vector<double>& w) {
    const std::size_t n = y.size();
    double sw = 0, mx = 0, my = 0, mt = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sw += w[i];
        mx += w[i] * x[i];
        my += w[i] * y[i];
        if (t) mt += w[i] * (*t)[i];
    }
    mx /= sw;
    my /= sw;
    mt /= sw;
    double sxx = 0, sxy = 0, sxt = 0, stt = 0, sty = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = x[i] - mx, dy = y[i] - my;
        sxx += w[i] * dx * dx;
        sxy += w[i] * dx * dy;
        if (t) {
            const double dt = (*t)[i] - mt;
            sxt += w[i] * dx * dt;
            stt += w[i] * dt * dt;
            sty += w[i] * dt * dy;
        }
    }
    LineFit f;
    if (t) {
        const double det = sxx * stt - sxt * sxt;
        f.slope = (sxy * stt - sty * sxt) / det;
        f.temperatureSlope = (sty * sxx - sxy * sxt) / det;
    } else {
        f.slope = sxy / sxx;
    }
    f.intercept = my - f.slope * mx - f.temperatureSlope * mt;
    return f;
}

}  // namespace

FitOutcome fitClosestPointIteration(const FitInput& in, bool ggirStoppingRule,
                                    const CalibrationOptions& options, const Progress& progress) {
    const std::size_t n = in.meansG.size();
    const bool withT = in.withTemperature();
    FitOutcome out;
    Coefficients& c = out.coefficients;
    if (withT) c.referenceTemperatureC = in.referenceTemperatureC;

    std::vector<double> weights(n, 1.0);
    std::vector<double> cur[3], proj[3];
    for (int a = 0; a < 3; ++a) {
        cur[a].resize(n);
        proj[a].resize(n);
    }
    double res = std::numeric_limits<double>::infinity();
    out.stopReason = "stopped at the iteration limit";
    for (int iter = 1; iter <= options.maxIterations; ++iter) {
        progress.checkCancel();
        out.iterations = iter;
        // Current calibration of every point, and its closest point on the unit sphere.
        bool degenerate = false;
        for (std::size_t i = 0; i < n; ++i) {
            double norm2 = 0;
            for (int a = 0; a < 3; ++a) {
                double v = (in.meansG[i][a] + c.offsetG[a]) * c.scale[a];
                if (withT) v += in.centredTemperatureC[i] * c.temperatureCoefficientGPerC[a];
                cur[a][i] = v;
                norm2 += v * v;
            }
            const double norm = std::sqrt(norm2);
            if (!(norm > 0) || !std::isfinite(norm)) degenerate = true;
            for (int a = 0; a < 3; ++a)
                proj[a][i] = cur[a][i] / norm;
        }
        if (degenerate) {
            out.iterations = iter - 1;
            out.stopReason = "a point reached the origin; the last coefficients were kept";
            break;
        }
        // Per axis: regress the closest points on the current values (and temperature).
        const Coefficients before = c;
        for (int a = 0; a < 3; ++a) {
            const LineFit f =
                weightedFit(proj[a], cur[a], withT ? &in.centredTemperatureC : nullptr, weights);
            for (std::size_t i = 0; i < n; ++i)
                cur[a][i] = f.intercept + f.slope * cur[a][i] +
                            (withT ? f.temperatureSlope * in.centredTemperatureC[i] : 0.0);
            c.offsetG[a] += f.intercept / (c.scale[a] * f.slope);
            if (withT)
                c.temperatureCoefficientGPerC[a] =
                    c.temperatureCoefficientGPerC[a] * f.slope + f.temperatureSlope;
            c.scale[a] *= f.slope;
        }
        // GGIR's res: 3 * mean(w * (cur - proj)^2 / sum(w)) over the n x 3 matrix, with
        // the weights of this iteration; then the new weights min(1/|r|, 100).
        double sumW = 0, weighted = 0;
        for (std::size_t i = 0; i < n; ++i)
            sumW += weights[i];
        for (std::size_t i = 0; i < n; ++i) {
            double r2 = 0;
            for (int a = 0; a < 3; ++a) {
                const double d = cur[a][i] - proj[a][i];
                r2 += d * d;
            }
            weighted += weights[i] * r2;
            weights[i] = std::min(1.0 / std::sqrt(r2), 100.0);
        }
        const double resNew = weighted / (static_cast<double>(n) * sumW);
        if (ggirStoppingRule) {
            if (std::fabs(resNew - res) < options.ggirTolerance) {
                out.stopReason = "stopped by GGIR's rule";
                break;
            }
        } else {
            double step = 0;
            for (int a = 0; a < 3; ++a) {
                step = std::max(step, std::fabs(c.offsetG[a] - before.offsetG[a]));
                step = std::max(step, std::fabs(c.scale[a] - before.scale[a]));
                // A slope in g/°C moves the calibration by this over 10 °C.
                step = std::max(step, 10 * std::fabs(c.temperatureCoefficientGPerC[a] -
                                                     before.temperatureCoefficientGPerC[a]));
            }
            if (step < options.convergedStepG) {
                out.stopReason = "converged";
                break;
            }
        }
        res = resNew;
    }
    out.weights = std::move(weights);
    return out;
}

}  // namespace accelcal::fit
