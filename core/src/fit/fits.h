// SPDX-License-Identifier: GPL-3.0-or-later
// The fit methods behind calibrate(): each takes still-window means (and centred
// temperatures) and returns coefficients in GGIR's convention, started at identity.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/progress.h"

namespace ceres {
class Problem;
}

namespace accelcal::fit {

struct FitInput {
    const std::vector<Vec3>& meansG;
    /// Temperatures centred on their mean (T - Tref); empty when temperature is not used.
    std::vector<double> centredTemperatureC;
    double referenceTemperatureC = std::numeric_limits<double>::quiet_NaN();

    bool withTemperature() const { return !centredTemperatureC.empty(); }
};

struct FitOutcome {
    Coefficients coefficients;
    int iterations = 0;
    std::string stopReason;
    /// The weight each point had at the solution (the loss's, or GGIR's min(1/|r|, 100)):
    /// the calibration uncertainty linearises the same weighted problem.
    std::vector<double> weights;
};

/// GGIR's g.calibrate update (docs/method.md 5.1 and 10). With ggirStoppingRule it stops exactly
/// where GGIR does (|change of res| < tol); otherwise when no coefficient moves more
/// than options.convergedStepG.
/// Both fits check progress.cancel at every iteration and throw Cancelled.
FitOutcome fitClosestPointIteration(const FitInput& input, bool ggirStoppingRule,
                                    const CalibrationOptions& options, const Progress& progress);

/// Adds the robust fit's residuals to problem: sum rho(||cal(m_i)|| - 1) under a Huber
/// loss of scale lossScaleG, in groups of points whose cost, J^T J and J^T r are those of
/// one ceres::HuberLoss block per point. The blocks keep a reference to input.
void addRobustResiduals(ceres::Problem& problem, const FitInput& input, double lossScaleG,
                        double* offset, double* scale, double* slope);

/// Ceres: minimise sum rho(||cal(m)|| - 1) with a Huber loss and the gains bounded,
/// from identity.
FitOutcome fitRobust(const FitInput& input, const CalibrationOptions& options,
                     const Progress& progress);

}  // namespace accelcal::fit
