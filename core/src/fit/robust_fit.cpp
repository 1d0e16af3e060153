// The robust method: nonlinear least squares on the distance of each calibrated still
// mean from the unit sphere, ||cal(m)|| - 1, with a Huber loss so that windows that were
// not quite still weigh less. Gains are bounded, so the collapse of METHOD.md (gains
// -> 0, every point on one spot of the sphere) is outside the search space.
#include <ceres/ceres.h>

#include <cmath>

#include "fits.h"

namespace accelcal::fit {
namespace {

struct SphereDistance {
    Vec3 mean;
    double centredTemperature;

    template <typename T>
    bool operator()(const T* offset, const T* scale, const T* slope, T* residual) const {
        T norm2(0.0);
        for (int a = 0; a < 3; ++a) {
            const T v = (T(mean[a]) + offset[a]) * scale[a] + T(centredTemperature) * slope[a];
            norm2 += v * v;
        }
        residual[0] = sqrt(norm2) - T(1.0);
        return true;
    }
};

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
        auto* cost = new ceres::AutoDiffCostFunction<SphereDistance, 1, 3, 3, 3>(
            new SphereDistance{in.meansG[i], withT ? in.centredTemperatureC[i] : 0.0});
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
    solverOptions.linear_solver_type = ceres::DENSE_QR;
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

    // Covariance of the estimate, (J'J)^-1 at the solution, scaled by the residual
    // variance (Ceres assumes unit variance).
    ceres::Covariance::Options covarianceOptions;
    covarianceOptions.algorithm_type = ceres::DENSE_SVD;
    covarianceOptions.null_space_rank = -1;
    ceres::Covariance covariance(covarianceOptions);
    std::vector<std::pair<const double*, const double*>> blocks = {{offset, offset},
                                                                   {scale, scale}};
    if (withT) blocks.emplace_back(slope, slope);
    const int parameters = withT ? 9 : 6;
    if (n > static_cast<std::size_t>(parameters) && covariance.Compute(blocks, &problem)) {
        const double variance = 2 * summary.final_cost / static_cast<double>(n - parameters);
        CoefficientErrors se;
        double block[9];
        covariance.GetCovarianceBlock(offset, offset, block);
        for (int a = 0; a < 3; ++a) se.offsetG[a] = std::sqrt(block[a * 4] * variance);
        covariance.GetCovarianceBlock(scale, scale, block);
        for (int a = 0; a < 3; ++a) se.scale[a] = std::sqrt(block[a * 4] * variance);
        if (withT) {
            covariance.GetCovarianceBlock(slope, slope, block);
            for (int a = 0; a < 3; ++a)
                se.temperatureCoefficientGPerC[a] = std::sqrt(block[a * 4] * variance);
        }
        out.standardError = se;
    }
    return out;
}

}  // namespace accelcal::fit
