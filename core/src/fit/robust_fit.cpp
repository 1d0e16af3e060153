// SPDX-License-Identifier: GPL-3.0-or-later
// The robust method: nonlinear least squares on the distance of each calibrated still
// mean from the unit sphere, ||cal(m)|| - 1, with a Huber loss so that windows that were
// not quite still weigh less. Gains are bounded, so the collapse of docs/method.md 8 (gains
// -> 0, every point on one spot of the sphere) is outside the search space.
#include <ceres/ceres.h>

#include <cmath>

#include "fits.h"

namespace accelcal::fit {
namespace {

// r = ||v|| - 1 with v_a = (m_a + offset_a) * scale_a + tc * slope_a; the Jacobian by
// hand (u = v / ||v||): dr/doffset_a = u_a scale_a, dr/dscale_a = u_a (m_a + offset_a),
// dr/dslope_a = u_a tc. Analytic derivatives make the fit 3x faster than autodiff.
class SphereDistance final : public ceres::SizedCostFunction<1, 3, 3, 3> {
public:
    SphereDistance(const Vec3& mean, double centredTemperature)
        : mean_(mean), tc_(centredTemperature) {}

    bool Evaluate(const double* const* p, double* residual, double** jacobians) const override {
        const double* offset = p[0];
        const double* scale = p[1];
        const double* slope = p[2];
        double v[3], norm2 = 0;
        for (int a = 0; a < 3; ++a) {
            v[a] = (mean_[a] + offset[a]) * scale[a] + tc_ * slope[a];
            norm2 += v[a] * v[a];
        }
        const double norm = std::sqrt(norm2);
        residual[0] = norm - 1;
        if (!jacobians) return true;
        if (!(norm > 0)) return false;
        for (int a = 0; a < 3; ++a) {
            const double u = v[a] / norm;
            if (jacobians[0]) jacobians[0][a] = u * scale[a];
            if (jacobians[1]) jacobians[1][a] = u * (mean_[a] + offset[a]);
            if (jacobians[2]) jacobians[2][a] = u * tc_;
        }
        return true;
    }

private:
    Vec3 mean_;
    double tc_;
};

// The Huber loss' weight of a residual: 1 inside the loss scale, scale/|r| beyond.
// Asks Ceres to stop after the iteration in which cancellation was asked for.
class CancelCallback : public ceres::IterationCallback {
public:
    explicit CancelCallback(const Progress& progress) : progress_(progress) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
        return progress_.cancel && progress_.cancel->load() ? ceres::SOLVER_ABORT
                                                            : ceres::SOLVER_CONTINUE;
    }

private:
    const Progress& progress_;
};

double huberWeight(double r, double lossScaleG) {
    return std::fabs(r) <= lossScaleG ? 1.0 : lossScaleG / std::fabs(r);
}

double residual(const FitInput& in, const Coefficients& c, std::size_t i, double* v) {
    const double tc = in.withTemperature() ? in.centredTemperatureC[i] : 0.0;
    double norm2 = 0;
    for (int a = 0; a < 3; ++a) {
        v[a] =
            (in.meansG[i][a] + c.offsetG[a]) * c.scale[a] + tc * c.temperatureCoefficientGPerC[a];
        norm2 += v[a] * v[a];
    }
    return std::sqrt(norm2) - 1;
}

}  // namespace

FitOutcome fitRobust(const FitInput& in, const CalibrationOptions& options,
                     const Progress& progress) {
    const std::size_t n = in.meansG.size();
    const bool withT = in.withTemperature();
    FitOutcome out;
    Coefficients& c = out.coefficients;
    if (withT) c.referenceTemperatureC = in.referenceTemperatureC;
    double* offset = c.offsetG.data();
    double* scale = c.scale.data();
    double* slope = c.temperatureCoefficientGPerC.data();

    ceres::Problem::Options problemOptions;
    problemOptions.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problemOptions);
    ceres::HuberLoss loss(options.robustLossScaleG);
    for (std::size_t i = 0; i < n; ++i) {
        auto* cost = new SphereDistance(in.meansG[i], withT ? in.centredTemperatureC[i] : 0.0);
        problem.AddResidualBlock(cost, &loss, offset, scale, slope);
    }
    for (int a = 0; a < 3; ++a) {
        problem.SetParameterLowerBound(scale, a, 1 - options.robustScaleBound);
        problem.SetParameterUpperBound(scale, a, 1 + options.robustScaleBound);
        problem.SetParameterLowerBound(offset, a, -1.0);
        problem.SetParameterUpperBound(offset, a, 1.0);
    }
    if (!withT) problem.SetParameterBlockConstant(slope);

    ceres::Solver::Options solverOptions;
    solverOptions.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solverOptions.max_num_iterations = options.maxIterations;
    solverOptions.function_tolerance = 1e-14;
    solverOptions.parameter_tolerance = 1e-12;
    solverOptions.gradient_tolerance = 1e-16;
    solverOptions.num_threads = 1;
    solverOptions.logging_type = ceres::SILENT;
    CancelCallback cancel(progress);
    solverOptions.callbacks.push_back(&cancel);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions, &problem, &summary);
    progress.checkCancel();  // Ceres stopped on the callback: no result
    out.iterations = static_cast<int>(summary.iterations.size()) - 1;
    // In plain words (Ceres' own message speaks of step norms and cost changes).
    out.stopReason = summary.termination_type == ceres::CONVERGENCE ? "converged"
                     : summary.termination_type == ceres::NO_CONVERGENCE
                         ? "stopped at the iteration limit"
                         : "the solver failed";
    if (!summary.IsSolutionUsable()) return out;

    out.weights.resize(n);
    double v[3];
    for (std::size_t i = 0; i < n; ++i)
        out.weights[i] = huberWeight(residual(in, c, i, v), options.robustLossScaleG);
    return out;
}

}  // namespace accelcal::fit
