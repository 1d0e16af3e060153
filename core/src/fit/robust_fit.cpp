// SPDX-License-Identifier: GPL-3.0-or-later
// The robust method: nonlinear least squares on the distance of each calibrated still
// mean from the unit sphere, ||cal(m)|| - 1, with a Huber loss so that windows that were
// not quite still weigh less. Gains are bounded, so the collapse of docs/method.md 8 (gains
// -> 0, every point on one spot of the sphere) is outside the search space.
#include <Eigen/Dense>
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

// Standard errors from the covariance of an M-estimate at the solution:
// sigma^2 (J' W J)^-1, with J the Jacobian of the residuals, W the Huber weights
// (1 inside the loss scale, scale/|r| beyond) and sigma^2 = sum w r^2 / (n - p).
// (Ceres' Covariance gives the same matrix but takes 20x longer on 60,000 windows.)
std::optional<CoefficientErrors> standardErrors(const FitInput& in, const Coefficients& c,
                                                double lossScaleG) {
    const std::size_t n = in.meansG.size();
    const int p = in.withTemperature() ? 9 : 6;
    if (n <= static_cast<std::size_t>(p)) return std::nullopt;
    Eigen::MatrixXd jtwj = Eigen::MatrixXd::Zero(p, p);
    double weightedSquares = 0;
    Eigen::VectorXd row(p);
    for (std::size_t i = 0; i < n; ++i) {
        const double tc = in.withTemperature() ? in.centredTemperatureC[i] : 0.0;
        double v[3], norm2 = 0;
        for (int a = 0; a < 3; ++a) {
            v[a] = (in.meansG[i][a] + c.offsetG[a]) * c.scale[a] + tc * c.temperatureCoefficientGPerC[a];
            norm2 += v[a] * v[a];
        }
        const double norm = std::sqrt(norm2);
        const double r = norm - 1;
        const double w = std::fabs(r) <= lossScaleG ? 1.0 : lossScaleG / std::fabs(r);
        for (int a = 0; a < 3; ++a) {
            const double u = v[a] / norm;
            row[a] = u * c.scale[a];
            row[3 + a] = u * (in.meansG[i][a] + c.offsetG[a]);
            if (p == 9) row[6 + a] = u * tc;
        }
        jtwj.selfadjointView<Eigen::Lower>().rankUpdate(row, w);
        weightedSquares += w * r * r;
    }
    const Eigen::MatrixXd information = jtwj.selfadjointView<Eigen::Lower>();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(information);
    if (!lu.isInvertible()) return std::nullopt;
    const Eigen::MatrixXd covariance = lu.inverse() * (weightedSquares / static_cast<double>(n - p));
    CoefficientErrors se;
    for (int a = 0; a < 3; ++a) {
        se.offsetG[a] = std::sqrt(covariance(a, a));
        se.scale[a] = std::sqrt(covariance(3 + a, 3 + a));
        se.temperatureCoefficientGPerC[a] = p == 9 ? std::sqrt(covariance(6 + a, 6 + a)) : 0.0;
    }
    return se;
}

}  // namespace

FitOutcome fitRobust(const FitInput& in, const CalibrationOptions& options) {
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
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions, &problem, &summary);
    out.iterations = static_cast<int>(summary.iterations.size()) - 1;
    out.stopReason = summary.message;
    if (!summary.IsSolutionUsable()) {
        out.stopReason = "the solver failed: " + summary.message;
        return out;
    }

    out.standardError = standardErrors(in, c, options.robustLossScaleG);
    return out;
}

}  // namespace accelcal::fit
