// SPDX-License-Identifier: GPL-3.0-or-later
// Fitting the calibration: CalibrationOptions in, one calibrate() call, a
// CalibrationResult out that says what happened (as Ceres' Options -> Solve -> Summary).
//
//   accelcal::CalibrationOptions options;           // robust method, gates, QC limits
//   accelcal::CalibrationResult r = accelcal::calibrate(points, options);
//   if (r.accepted) use(r.coefficients);            // a refused fit is never applied
//   std::cout << r.briefReport();
//
// Every method starts at identity and keeps each still point's own direction, so none
// can fall into the trap of docs/method.md 8 (gains -> 0, every point collapsed onto one
// point of the sphere); the QC also refuses implausible coefficients.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/coefficients.h"
#include "accelcal/findings.h"
#include "accelcal/gates.h"
#include "accelcal/identifiability.h"
#include "accelcal/progress.h"
#include "accelcal/stillness.h"

namespace accelcal {

enum class FitMethod {
    Ggir,       // GGIR's g.calibrate iteration exactly, early stopping rule included
    Converged,  // the same update iterated to convergence
    Robust,     // Ceres least squares on ||cal|| - 1, robust loss, bounded gains
};

const char* methodName(FitMethod method);  // "ggir", "converged", "robust"
/// Parses a method name; throws Error for an unknown one.
FitMethod parseMethod(const std::string& name);

struct CalibrationOptions {
    /// Robust by default: it reaches the converged fit's coefficients (to 1e-4 mg on
    /// simulated recordings) in 3-4 iterations instead of 60-1000, and gives standard errors.
    FitMethod method = FitMethod::Robust;
    /// Fit temperature terms when the points carry a varying temperature (GGIR's rule:
    /// off when the SD is below 0.01 °C or the mean above 120 °C).
    bool useTemperature = true;
    GateOptions gates;
    /// Whether the still windows determine the fit: distinct orientations, their
    /// spread, the calibration uncertainty (identifiability.h).
    IdentifiabilityOptions identifiability;
    // Acceptance (QC).
    double acceptErrorMg = 10;                     // the error after must be below this
    double maxScaleDeviation = 0.2;                // |scale - 1| below this (omconvert's check)
    double maxOffsetG = 0.41;                      // |offset| below this (omconvert's check)
    double maxTemperatureCoefficientGPerC = 0.02;  // |slope| below this (omconvert's check)
    // Iteration (ggir, converged).
    int maxIterations = 1000;
    double ggirTolerance = 1e-10;   // GGIR's tol on the change of its res
    double convergedStepG = 1e-10;  // converged: stop when no coefficient moves more
    // Robust.
    double robustLossScaleG = 0.005;  // Huber loss: quadratic below, linear above
    double robustScaleBound = 0.5;    // gains kept within 1 ± this while solving
};

/// Standard errors of the coefficients, from the jackknife over orientation clusters
/// (identifiability.h), for every method.
struct CoefficientErrors {
    std::array<double, 3> offsetG{}, scale{}, temperatureCoefficientGPerC{};
};

/// The vector magnitude ||v|| of the still means: the seed write-up's quality figures.
struct NormStatistics {
    double meanG = std::numeric_limits<double>::quiet_NaN();  // mean ||v||, ideally 1 g
    double sdMg = std::numeric_limits<double>::quiet_NaN();   // its SD, ideally the noise alone
};
NormStatistics normStatistics(const StillPoints& points, const Coefficients& coefficients);

struct CalibrationResult {
    FitMethod method = FitMethod::Robust;
    bool fitted = false;        // a fit ran (the gates passed)
    bool accepted = false;      // the QC accepted it: only then is it applied
    Coefficients coefficients;  // what the fit found; identity when it did not run
    std::optional<CoefficientErrors> standardError;
    bool temperatureAvailable = false;  // the points carried temperature
    bool temperatureUsed = false;
    std::size_t stillWindows = 0;
    double errorBeforeMg = 0;  // mean | ||m|| - 1 | over the still means
    double errorAfterMg = std::numeric_limits<double>::quiet_NaN();
    NormStatistics normBefore, normAfter;  // ||m|| before, ||cal(m)|| with the coefficients
    /// Still means clustered by orientation (identifiability.h): how many, and the
    /// eigenvalues of their spread (ascending).
    std::size_t distinctOrientations = 0;
    std::array<double, 3> orientationSpread{0, 0, 0};
    /// 95 % bound on the corrected norm's error, worst direction and temperature, in mg
    /// (infinite: undetermined; NaN: not known, as for coefficients from GGIR's CSV).
    double calibrationUncertaintyMg = std::numeric_limits<double>::quiet_NaN();
    int iterations = 0;
    std::string stopReason;  // why the solver stopped
    GateReport gates;
    /// The verdict first, then refusals, warnings and notes: codes with sentences.
    std::vector<Finding> findings;
    /// Where the coefficients came from when they were given, not fitted ("" for a fit).
    std::string coefficientsFrom;
    /// The recording given coefficients were fitted on, and its device serial ("" when
    /// the file does not say).
    std::string coefficientsRecording, coefficientsSerial;

    /// The findings' sentences, in order (the JSON's "qc").
    std::vector<std::string> qc() const { return sentencesOf(findings); }

    /// A fit ran, or coefficients were given: either way there are coefficients to show.
    bool hasCoefficients() const { return fitted || !coefficientsFrom.empty(); }

    /// The coefficients to apply: the fit's when accepted, identity otherwise.
    Coefficients applied() const { return accepted ? coefficients : Coefficients{}; }
    std::string briefReport() const;
};

/// Throws Cancelled when progress.cancel is set (checked at every iteration of the fit).
CalibrationResult calibrate(const StillPoints& points, const CalibrationOptions& options = {},
                            const Progress& progress = {});

/// Errors closer than this count as equal (GGIR rounds them to 5 decimals of g).
constexpr double kErrorResolutionMg = 0.01;

/// The acceptance rules (QC) for fitted coefficients with these errors: one refusal per
/// failed rule; empty when acceptable.
std::vector<Finding> acceptanceProblems(const Coefficients& coefficients, double errorBeforeMg,
                                        double errorAfterMg, const CalibrationOptions& options);

/// Coefficients from elsewhere (another recording of the same device, for a short or
/// failed recording).
struct GivenCoefficients {
    Coefficients coefficients;
    std::string source;  // where they came from, for the result
    /// Their calibration uncertainty on the recording they were fitted on (NaN: not
    /// known, as for GGIR's CSV).
    double uncertaintyMg = std::numeric_limits<double>::quiet_NaN();
    /// What choosing or reading them found (another device's, temperature terms left
    /// out...): refusals among them keep them from being applied.
    std::vector<Finding> findings;
    std::string recording, serial;  // the recording they were fitted on, its serial ("": not known)
};

/// Given coefficients judged on this recording's still points. Accepted (applied) when
/// they are plausible, their uncertainty (when known) is within the limit and, where
/// there are still points to check them on, they do not raise the error by more than
/// kGivenCoefficientsToleranceMg. Temperature terms are dropped, with a note, when the
/// recording has no temperature.
CalibrationResult evaluateGivenCoefficients(const StillPoints& points,
                                            const GivenCoefficients& given,
                                            bool recordingHasTemperature,
                                            const CalibrationOptions& options);
/// The error given coefficients may add before they are refused: a few windows' noise.
constexpr double kGivenCoefficientsToleranceMg = 1.0;

/// Mean | ||cal(m)|| - 1 | over the points, in g, with these coefficients.
double calibrationErrorG(const StillPoints& points, const Coefficients& coefficients);

}  // namespace accelcal
