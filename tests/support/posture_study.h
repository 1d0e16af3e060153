// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation study behind the identifiability rules: recordings reduced to their
// still windows, with a known truth, in random posture layouts, each calibrated by
// every method and judged against the truth over the whole sphere (every direction of
// gravity, the recording's temperatures), not on the postures the fit was bent to.
//
// A case: 2-40 postures (directions uniform on the sphere; or 4-7 of them that pass the
// sphere gate, the layout that fooled the fits before; or crowded near a plane; or the 8
// corners of a cube; or its 6 faces), 2-200 windows in each; per-sample noise of
// 2-15 mg averaged over a 10 s window at 25-100 Hz; within a posture, windows wander
// by about 1.5° and share a radial error of up to 2 mg (SD): what windows of one
// posture have in common that the model does not fit (cross-axis sensitivity,
// non-linearity), so they are not independent; offsets up to ±0.1 g, gains 0.95-1.05;
// half the cases with temperature drift (slopes up to ±2 mg/°C, 20-34 °C), a quarter
// with a temperature channel but no drift, a quarter without temperature.
//
// tests/core/test_identifiability.cpp runs a seeded subset; tests/bench/
// bench_identifiability.cpp prints the whole table.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "accelcal/calibration.h"

namespace accelcal::test {

enum class PostureLayout { Random, FewCoveringTheSphere, NearAPlane, CubeCorners, CubeFaces };
const char* layoutName(PostureLayout layout);

struct PostureCase {
    std::uint64_t seed = 1;
    PostureLayout layout = PostureLayout::Random;
    int postures = 10;
    int maxWindowsPerPosture = 50;  // each posture holds 2..this many windows
    double noiseMg = 5;             // per sample
    double sharedErrorMg = 1;       // SD of the radial error a posture's windows share
    double wanderDeg = 1.5;         // SD of a window's direction around its posture's
    bool temperatureChannel = true;
    bool temperatureDrift = true;
};

/// A random case of the study's design, from its seed.
PostureCase randomPostureCase(std::uint64_t seed);

struct PostureRecording {
    StillPoints points;
    Coefficients truth;  // the calibration that undoes the sensor's error
};
PostureRecording simulatePostures(const PostureCase& c);

/// | ||cal(raw(u, T))|| - 1 | over 2,000 directions u and the ends and middle of the
/// points' temperature span, in mg, where raw(u, T) is what the sensor reads when
/// gravity is along u at temperature T.
struct WholeSphereError {
    double meanMg = 0, maxMg = 0;
};
WholeSphereError wholeSphereError(const Coefficients& applied, const PostureRecording& recording);

/// How far correction a is from correction b: the largest | ||a(raw)|| - 1 | over
/// 2,000 directions u and the two temperatures, where raw is what b maps onto u; in mg.
double correctionDistanceMg(const Coefficients& a, const Coefficients& b,
                            std::array<double, 2> temperaturesC);

/// Each orientation cluster left out in turn and the rest refitted for real (no
/// linearisation, the gates opened): the farthest any refit moves the correction from
/// the fit on all points, in mg. An independent check of the calibration uncertainty.
double leaveOneOrientationOutMg(const StillPoints& points, const CalibrationResult& fit,
                                const CalibrationOptions& options);

/// One case calibrated by one method.
struct StudyOutcome {
    PostureCase c;
    FitMethod method = FitMethod::Robust;
    std::size_t distinctOrientations = 0;
    bool fitted = false, accepted = false;
    double boundMg = 0;              // the calibration uncertainty reported
    WholeSphereError before, after;  // identity, and the fitted coefficients
    std::string verdict;             // the first refusal's code, or "calibrated"
    /// The fit made the whole sphere worse (mean error up).
    bool worse() const { return fitted && after.meanMg > before.meanMg; }
    /// A fit worth applying: the whole sphere better, and within the limit everywhere.
    bool good(double limitMg) const {
        return fitted && after.meanMg < before.meanMg && after.maxMg <= limitMg;
    }
    /// The reported bound covers the true error of the fitted correction.
    bool covered() const { return after.maxMg <= boundMg; }
};

StudyOutcome runPostureCase(const PostureCase& c, FitMethod method,
                            const CalibrationOptions& options = {});

}  // namespace accelcal::test
