// SPDX-License-Identifier: GPL-3.0-or-later
// Can the still windows determine a calibration? Windows of one posture (a night on
// one side, an hour on a desk) share their orientation and whatever error comes with
// it, so they are not independent: a fit bent to five postures can reach 0.2 mg on
// those five and be 100 mg off elsewhere. Two measures, both on the orientations:
//
//  * the distinct orientations: the still means clustered by direction, and how they
//    spread (the eigenvalues of their second moment: near 0 for a plane or a line);
//  * the calibration uncertainty: how far the fitted correction may be from the true
//    one, as a 95 % bound on | ||corrected|| - 1 | over every direction of gravity and
//    the temperatures the recording saw. Its covariance is a jackknife over the
//    orientation clusters (each left out in turn, the fit linearised at the solution),
//    so it grows when one posture alone decides a coefficient; the bound is the 95th
//    percentile of the worst direction's error over draws from it (Student's t with
//    clusters - 1 degrees of freedom), plus the step the fit still had to go when it
//    stopped early (GGIR's rule does).
//
// docs/method.md ("Identifiability") gives the reasoning and the simulation study that
// chose the defaults (tests/support/posture_study.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "accelcal/coefficients.h"
#include "accelcal/stillness.h"

namespace accelcal {

struct IdentifiabilityOptions {
    /// Still means within this angle of a cluster's first window belong to its posture.
    double orientationRadiusDeg = 15;
    /// Fewer distinct orientations than this: the fit cannot be checked (6 or 9
    /// coefficients, and each orientation must be left out once).
    std::size_t minOrientations = 8;
    /// The orientations lie close to a plane (a line) when the smallest (middle)
    /// eigenvalue of their second moment is below this: 1/3 for a full sphere, 0 for
    /// a plane; orientations all 8° off a plane give 0.02.
    double minSpreadEigenvalue = 0.02;
    /// A fit whose calibration uncertainty is above this is refused.
    double maxUncertaintyMg = 5;
};

/// The still means grouped by orientation.
struct OrientationClusters {
    std::vector<std::uint32_t> clusterOf;  // per point, the index of its cluster
    std::vector<Vec3> direction;           // per cluster, the unit mean direction
    std::vector<std::uint32_t> size;       // per cluster, its points
    /// Eigenvalues of (1/clusters) * sum of d d' over the cluster directions, ascending:
    /// (1/3, 1/3, 1/3) for orientations all round the sphere, (0, 1/2, 1/2) for a great
    /// circle, (0, 0, 1) for one axis.
    std::array<double, 3> spread{0, 0, 0};

    std::size_t count() const { return direction.size(); }
};

/// n directions spread evenly over the unit sphere (a Fibonacci lattice): 500 leave no
/// gap wider than about 9°.
std::vector<Vec3> evenlySpreadDirections(int n);

/// Leader clustering in the points' order (time order): each point joins the first
/// cluster whose first point is within radiusDeg, or starts one. Deterministic.
OrientationClusters clusterOrientations(const std::vector<Vec3>& meansG, double radiusDeg);

struct CalibrationUncertainty {
    /// 95 % bound on the corrected norm's error, worst direction and temperature, in mg;
    /// infinite when the clusters cannot determine the coefficients.
    double boundMg = std::numeric_limits<double>::infinity();
    bool determined = false;  // every cluster can be left out and the rest still fit
    Vec3 worstDirection{0, 0, 1};
    double worstTemperatureC = std::numeric_limits<double>::quiet_NaN();
    /// The coefficients' covariance (offset x y z, scale x y z[, slope x y z]), row by row.
    std::vector<double> covariance;
    int parameters = 0;
};

/// The calibration uncertainty of coefficients fitted to points with these weights
/// (the weights the fit gave each point at its solution; 1 for plain least squares),
/// over points.temperatureSpanC when the coefficients have temperature terms.
CalibrationUncertainty calibrationUncertainty(const StillPoints& points,
                                              const std::vector<double>& weights,
                                              const Coefficients& fitted,
                                              const OrientationClusters& clusters);

}  // namespace accelcal
