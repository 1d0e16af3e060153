// SPDX-License-Identifier: GPL-3.0-or-later
// The robust method: nonlinear least squares on the distance of each calibrated still
// mean from the unit sphere, ||cal(m)|| - 1, with a Huber loss so that windows that were
// not quite still weigh less. Gains are bounded, so the collapse of docs/method.md 8 (gains
// -> 0, every point on one spot of the sphere) is outside the search space.
#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fits.h"

namespace accelcal::fit {
namespace {

// v = cal(m) of point i, v_a = (m_a + offset_a) * scale_a + tc * slope_a; returns ||v||.
double calibratedNorm(const FitInput& in, std::size_t i, const double* offset, const double* scale,
                      const double* slope, double* v) {
    const double tc = in.withTemperature() ? in.centredTemperatureC[i] : 0.0;
    double norm2 = 0;
    for (int a = 0; a < 3; ++a) {
        v[a] = (in.meansG[i][a] + offset[a]) * scale[a] + tc * slope[a];
        norm2 += v[a] * v[a];
    }
    return std::sqrt(norm2);
}

// The Huber loss of one residual r as Ceres applies it (ceres::HuberLoss, then its
// corrector): rho(s) of s = r^2, and sqrt(rho'(s)), the factor on the residual and its
// Jacobian row. Ceres' corrector reduces to that factor because Huber's rho'' <= 0.
struct HuberTerm {
    double rho;
    double sqrtRho1;
};

HuberTerm huber(double r, double lossScaleG) {
    const double s = r * r, b = lossScaleG * lossScaleG;
    if (!(s > b)) return {s, 1.0};
    const double absR = std::sqrt(s);
    return {2 * lossScaleG * absR - b,
            std::sqrt(std::max(std::numeric_limits<double>::min(), lossScaleG / absR))};
}

constexpr int kCoefficients = 9;  // offset, scale, slope: 3 each
constexpr int kGroupResiduals = kCoefficients + 1;
// Points per residual block: Ceres' memory is per block, the QR's cost per point.
constexpr std::size_t kPointsPerGroup = 512;

// The residuals r_i = ||cal(m_i)|| - 1 of a group of points, each under the Huber loss, handed to
// Ceres in compressed form. Ceres keeps a residual, a Jacobian row and a block for every residual
// block: one block per still window cost 300 B a window (heaptrack, 30 days). A group hands over
// instead the 9 rows of R and Q^T r from a QR of its corrected Jacobian J = QR, and a tenth
// residual, with no Jacobian, that carries the rest of the cost. J^T J, J^T r and the cost
// sum rho(r_i^2) are those of the points one by one under ceres::HuberLoss, so every
// Levenberg-Marquardt step is the same step (up to rounding).
// The Jacobian by hand (u = v / ||v||): dr/doffset_a = u_a scale_a, dr/dscale_a = u_a (m_a +
// offset_a), dr/dslope_a = u_a tc. Analytic derivatives make the fit 3x faster than autodiff.
class SphereDistances final : public ceres::SizedCostFunction<kGroupResiduals, 3, 3, 3> {
public:
    SphereDistances(const FitInput& in, std::size_t first, std::size_t count, double lossScaleG)
        : in_(in), first_(first), count_(count), lossScaleG_(lossScaleG) {}

    bool Evaluate(const double* const* p, double* residual, double** jacobians) const override {
        const double* offset = p[0];
        const double* scale = p[1];
        const double* slope = p[2];
        const auto n = static_cast<Eigen::Index>(count_);
        Eigen::Matrix<double, Eigen::Dynamic, kCoefficients> J;
        Eigen::VectorXd r;
        if (jacobians) {
            J.resize(n, kCoefficients);
            r.resize(n);
        }
        double rhoSum = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const std::size_t point = first_ + static_cast<std::size_t>(i);
            double v[3];
            const double norm = calibratedNorm(in_, point, offset, scale, slope, v);
            const HuberTerm h = huber(norm - 1, lossScaleG_);
            rhoSum += h.rho;
            if (!jacobians) continue;
            if (!(norm > 0)) return false;
            r[i] = h.sqrtRho1 * (norm - 1);
            for (int a = 0; a < 3; ++a) {
                const double u = h.sqrtRho1 * v[a] / norm;
                J(i, a) = u * scale[a];
                J(i, 3 + a) = u * (in_.meansG[point][a] + offset[a]);
                J(i, 6 + a) = in_.withTemperature() ? u * in_.centredTemperatureC[point] : 0.0;
            }
        }
        std::fill(residual, residual + kGroupResiduals, 0.0);
        if (!jacobians) {  // only the cost is asked for
            residual[0] = std::sqrt(rhoSum);
            return true;
        }
        const Eigen::HouseholderQR<decltype(J)> qr(J);
        const Eigen::VectorXd qtr = qr.householderQ().adjoint() * r;
        const Eigen::Index rows = std::min<Eigen::Index>(n, kCoefficients);
        for (Eigen::Index k = 0; k < rows; ++k)
            residual[k] = qtr[k];
        // sum rho >= sum rho' r^2 >= |Q^T r|^2 for Huber; max() only absorbs rounding.
        residual[kCoefficients] = std::sqrt(std::max(0.0, rhoSum - qtr.head(rows).squaredNorm()));
        for (int block = 0; block < 3; ++block) {
            if (!jacobians[block]) continue;
            std::fill(jacobians[block], jacobians[block] + kGroupResiduals * 3, 0.0);
            for (Eigen::Index k = 0; k < rows; ++k)
                for (int c = 0; c < 3; ++c)
                    if (k <= 3 * block + c)  // R is the upper triangle of matrixQR()
                        jacobians[block][k * 3 + c] = qr.matrixQR()(k, 3 * block + c);
        }
        return true;
    }

private:
    const FitInput& in_;
    std::size_t first_, count_;
    double lossScaleG_;
};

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

// The Huber loss' weight of a residual: 1 inside the loss scale, scale/|r| beyond.
double huberWeight(double r, double lossScaleG) {
    return std::fabs(r) <= lossScaleG ? 1.0 : lossScaleG / std::fabs(r);
}

}  // namespace

void addRobustResiduals(ceres::Problem& problem, const FitInput& in, double lossScaleG,
                        double* offset, double* scale, double* slope) {
    const std::size_t n = in.meansG.size();
    for (std::size_t first = 0; first < n; first += kPointsPerGroup)
        problem.AddResidualBlock(
            new SphereDistances(in, first, std::min(kPointsPerGroup, n - first), lossScaleG),
            nullptr, offset, scale, slope);
}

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

    ceres::Problem problem;
    addRobustResiduals(problem, in, options.robustLossScaleG, offset, scale, slope);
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
        out.weights[i] = huberWeight(calibratedNorm(in, i, offset, scale, slope, v) - 1,
                                     options.robustLossScaleG);
    return out;
}

}  // namespace accelcal::fit
