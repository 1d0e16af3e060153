// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/identifiability.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "simulate/random.h"

namespace accelcal {
namespace {

constexpr double kDegree = M_PI / 180;

Vec3 unit(const Vec3& v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return n > 0 ? Vec3{v[0] / n, v[1] / n, v[2] / n} : Vec3{0, 0, 0};
}

double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Where the calibration's error is looked for: the error varies slowly with direction
// (a quadratic form in it), so 500 directions find its worst.
const std::vector<Vec3>& sphereDirections() {
    static const std::vector<Vec3> directions = evenlySpreadDirections(500);
    return directions;
}

// The Jacobian of ||cal(m)|| at the fitted coefficients with respect to (offset, scale,
// slope) for a point whose corrected value has direction u: (u_a s_a, u_a (m_a + o_a),
// u_a tc). The fit's residuals and the calibration function share it.
void gradient(const Vec3& u, const Vec3& shifted, double tc, const Coefficients& c, int p,
              double* row) {
    for (int a = 0; a < 3; ++a) {
        row[a] = u[a] * c.scale[a];
        row[3 + a] = u[a] * shifted[a];
        if (p == 9) row[6 + a] = u[a] * tc;
    }
}

// The number of degrees of freedom of the t distribution's chi-squared, as normals.
double chiSquared(simulate::Random& random, int dof) {
    double s = 0;
    for (int k = 0; k < dof; ++k) {
        const double z = random.normal();
        s += z * z;
    }
    return s;
}

}  // namespace

std::vector<Vec3> evenlySpreadDirections(int n) {
    std::vector<Vec3> d(static_cast<std::size_t>(std::max(n, 0)));
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1 - (2 * i + 1) / static_cast<double>(n);
        const double r = std::sqrt(1 - z * z);
        d[static_cast<std::size_t>(i)] = {r * std::cos(golden * i), r * std::sin(golden * i), z};
    }
    return d;
}

OrientationClusters clusterOrientations(const std::vector<Vec3>& means, double radiusDeg) {
    OrientationClusters out;
    out.clusterOf.resize(means.size());
    const double minCos = std::cos(radiusDeg * kDegree);
    std::vector<Vec3> leaders, sums;
    for (std::size_t i = 0; i < means.size(); ++i) {
        const Vec3 u = unit(means[i]);
        std::size_t found = leaders.size();
        double best = minCos;
        for (std::size_t k = 0; k < leaders.size(); ++k) {
            const double c = dot(u, leaders[k]);
            if (c >= best) {
                best = c;
                found = k;
            }
        }
        if (found == leaders.size()) {
            leaders.push_back(u);
            sums.push_back({0, 0, 0});
            out.size.push_back(0);
        }
        for (int a = 0; a < 3; ++a)
            sums[found][a] += u[a];
        ++out.size[found];
        out.clusterOf[i] = static_cast<std::uint32_t>(found);
    }
    out.direction.reserve(sums.size());
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (const Vec3& s : sums) {
        const Vec3 d = unit(s);
        out.direction.push_back(d);
        const Eigen::Vector3d v(d[0], d[1], d[2]);
        moment += v * v.transpose();
    }
    if (!sums.empty()) {
        moment /= static_cast<double>(sums.size());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moment);
        for (int a = 0; a < 3; ++a)
            out.spread[a] = std::max(0.0, eigen.eigenvalues()[a]);
    }
    return out;
}

CalibrationUncertainty calibrationUncertainty(const StillPoints& points,
                                              const std::vector<double>& weights,
                                              const Coefficients& c,
                                              const OrientationClusters& clusters) {
    using Matrix = Eigen::MatrixXd;
    using Vector = Eigen::VectorXd;
    CalibrationUncertainty out;
    const bool withT = c.usesTemperature() && points.hasTemperature();
    const int p = withT ? 9 : 6;
    out.parameters = p;
    const std::size_t n = points.size(), g = clusters.count();
    if (n == 0 || g < 2 || clusters.clusterOf.size() != n || weights.size() != n) return out;

    // Information and score, in all and per orientation cluster: A = sum w J'J,
    // s = sum w J' r, with r = ||cal(m)|| - 1.
    Matrix all = Matrix::Zero(p, p);
    std::vector<Matrix> information(g, Matrix::Zero(p, p));
    std::vector<Vector> score(g, Vector::Zero(p));
    Vector row(p);
    for (std::size_t i = 0; i < n; ++i) {
        const double tc = withT ? points.temperatureC[i] - c.referenceTemperatureC : 0.0;
        Vec3 v, shifted;
        for (int a = 0; a < 3; ++a) {
            shifted[a] = points.meanG[i][a] + c.offsetG[a];
            v[a] = shifted[a] * c.scale[a] + tc * c.temperatureCoefficientGPerC[a];
        }
        const double norm = std::sqrt(dot(v, v));
        if (!(norm > 0) || !std::isfinite(norm)) return out;
        gradient(unit(v), shifted, tc, c, p, row.data());
        const std::uint32_t k = clusters.clusterOf[i];
        information[k].selfadjointView<Eigen::Lower>().rankUpdate(row, weights[i]);
        score[k] += weights[i] * (norm - 1) * row;
    }
    Vector total = Vector::Zero(p);
    for (std::size_t k = 0; k < g; ++k) {
        information[k] = information[k].selfadjointView<Eigen::Lower>();
        all += information[k];
        total += score[k];
    }
    // Singular, or so near it that a cluster's removal cannot be solved for: undetermined.
    const Eigen::SelfAdjointEigenSolver<Matrix> whole(all);
    const double largest = whole.eigenvalues().maxCoeff();
    const double floor = largest * 1e-12;
    if (!(whole.eigenvalues().minCoeff() > floor)) return out;
    // The step the fit still had to go (GGIR's rule stops early): a bias, not noise.
    const Vector unconverged = -all.ldlt().solve(total);

    // Each cluster left out in turn: one Gauss-Newton step from the solution on the rest.
    std::vector<Vector> leftOut(g);
    Vector mean = Vector::Zero(p);
    for (std::size_t k = 0; k < g; ++k) {
        const Matrix rest = all - information[k];
        const Eigen::SelfAdjointEigenSolver<Matrix> eigen(rest);
        if (!(eigen.eigenvalues().minCoeff() > floor))
            return out;  // one posture decides a coefficient
        leftOut[k] = -eigen.eigenvectors() * (eigen.eigenvectors().transpose() * (total - score[k]))
                                                 .cwiseQuotient(eigen.eigenvalues());
        mean += leftOut[k];
    }
    mean /= static_cast<double>(g);
    Matrix covariance = Matrix::Zero(p, p);
    for (const Vector& d : leftOut)
        covariance += (d - mean) * (d - mean).transpose();
    covariance *= static_cast<double>(g - 1) / static_cast<double>(g);
    out.determined = true;
    out.covariance.assign(covariance.data(), covariance.data() + p * p);

    // The calibration function's gradient at every direction and at the ends of the
    // temperature span (the error is linear in the temperature, so the ends bound it).
    std::vector<double> temperatures;
    if (withT && std::isfinite(points.temperatureSpanC[0]) &&
        std::isfinite(points.temperatureSpanC[1]))
        temperatures = {points.temperatureSpanC[0], points.temperatureSpanC[1]};
    else if (withT)
        temperatures = {c.referenceTemperatureC};
    else
        temperatures = {std::numeric_limits<double>::quiet_NaN()};
    const std::vector<Vec3>& directions = sphereDirections();
    Matrix grad(static_cast<Eigen::Index>(directions.size() * temperatures.size()), p);
    Eigen::Index r = 0;
    for (double t : temperatures) {
        const double tc = withT ? t - c.referenceTemperatureC : 0.0;
        for (const Vec3& u : directions) {
            // The raw value the fitted calibration maps onto u at this temperature.
            Vec3 shifted;
            for (int a = 0; a < 3; ++a)
                shifted[a] = (u[a] - tc * c.temperatureCoefficientGPerC[a]) / c.scale[a];
            gradient(u, shifted, tc, c, p, row.data());
            grad.row(r++) = row.transpose();
        }
    }

    // The worst direction's error over draws from the covariance (Student's t with
    // clusters - 1 degrees of freedom), plus the unconverged step; its 95th percentile.
    const Eigen::SelfAdjointEigenSolver<Matrix> eigen(covariance);
    const Matrix root =
        eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
    const Matrix rootGrad = grad * root;  // rows: directions; columns: draws' axes
    const Vector bias = grad * unconverged;
    constexpr int kDraws = 2000;
    const int dof = static_cast<int>(g - 1);
    simulate::Random random(20261216);
    std::vector<double> worst(kDraws);
    std::vector<Eigen::Index> worstRow(kDraws);
    Vector z(p);
    for (int d = 0; d < kDraws; ++d) {
        for (int j = 0; j < p; ++j)
            z[j] = random.normal();
        const double t = dof >= 200 ? 1.0 : std::sqrt(dof / chiSquared(random, dof));
        const Vector e = (bias + rootGrad * z * t).cwiseAbs();
        worst[d] = e.maxCoeff(&worstRow[d]);
    }
    std::vector<int> order(kDraws);
    for (int d = 0; d < kDraws; ++d)
        order[d] = d;
    const int at = static_cast<int>(0.95 * kDraws);
    std::nth_element(order.begin(), order.begin() + at, order.end(),
                     [&](int a, int b) { return worst[a] < worst[b]; });
    out.boundMg = worst[order[at]] * 1000;
    const Eigen::Index where = worstRow[order[at]];
    out.worstDirection = directions[static_cast<std::size_t>(where) % directions.size()];
    out.worstTemperatureC = temperatures[static_cast<std::size_t>(where) / directions.size()];
    return out;
}

}  // namespace accelcal
