// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/calibration.h"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>

#include "accelcal/error.h"
#include "fit/fits.h"

namespace accelcal {
namespace {

const char* const kAxis[3] = {"x", "y", "z"};

struct TemperatureDecision {
    bool use = false;
    double meanC = std::numeric_limits<double>::quiet_NaN();
    std::optional<Finding> note;  // why not, when it is available but not used
};

// GGIR's rule, applied to the still windows the fit uses: temperature is off when it
// barely varies (SD < 0.01 °C: the terms cannot be estimated) or is implausible (> 120).
TemperatureDecision decideTemperature(const StillPoints& p, bool wanted) {
    TemperatureDecision d;
    if (!p.hasTemperature() || p.size() < 2) return d;
    double sum = 0;
    for (double t : p.temperatureC) {
        if (!std::isfinite(t)) {
            d.note =
                makeFinding(finding::kTemperatureMissing, FindingKind::Note,
                            "Temperature was not used: some still windows have no temperature.");
            return d;
        }
        sum += t;
    }
    d.meanC = sum / static_cast<double>(p.size());
    double ss = 0;
    for (double t : p.temperatureC)
        ss += (t - d.meanC) * (t - d.meanC);
    const double sd = std::sqrt(ss / static_cast<double>(p.size() - 1));
    if (!wanted) {
        d.note = makeFinding(finding::kTemperatureOff, FindingKind::Note,
                             "Temperature was not used: switched off.");
    } else if (sd < 0.01) {
        d.note = makeFinding(
            finding::kTemperatureConstant, FindingKind::Note,
            "Temperature was not used: it varies by less than 0.01 °C across the still windows.");
    } else if (d.meanC > 120) {
        d.note =
            makeFinding(finding::kTemperatureImplausible, FindingKind::Note,
                        "Temperature was not used: its mean, %.1f °C, is not plausible.", d.meanC);
    } else {
        d.use = true;
    }
    return d;
}

// The bounds any applied coefficients must keep (omconvert's checks).
std::vector<Finding> implausibleCoefficients(const Coefficients& c, const CalibrationOptions& o) {
    std::vector<Finding> why;
    for (int a = 0; a < 3; ++a) {
        if (!(std::fabs(c.scale[a] - 1) < o.maxScaleDeviation))
            why.push_back(
                makeFinding(finding::kScaleImplausible, FindingKind::Refusal,
                            "The %s gain, %.4g, is implausible: it is %.0f%% or more from 1.",
                            kAxis[a], c.scale[a], o.maxScaleDeviation * 100));
        if (!(std::fabs(c.offsetG[a]) < o.maxOffsetG))
            why.push_back(makeFinding(finding::kOffsetImplausible, FindingKind::Refusal,
                                      "The %s offset, %.4g g, is implausible: beyond ±%.2g g.",
                                      kAxis[a], c.offsetG[a], o.maxOffsetG));
        if (!(std::fabs(c.temperatureCoefficientGPerC[a]) < o.maxTemperatureCoefficientGPerC))
            why.push_back(makeFinding(
                finding::kTemperatureSlopeImplausible, FindingKind::Refusal,
                "The %s temperature slope, %.3g g/°C, is implausible: beyond ±%.2g g/°C.", kAxis[a],
                c.temperatureCoefficientGPerC[a], o.maxTemperatureCoefficientGPerC));
    }
    return why;
}

bool finiteCoefficients(const Coefficients& c) {
    bool finite = true;
    for (int a = 0; a < 3; ++a)
        finite = finite && std::isfinite(c.offsetG[a]) && std::isfinite(c.scale[a]) &&
                 std::isfinite(c.temperatureCoefficientGPerC[a]);
    return finite;
}

// The identifiability rules: enough distinct orientations, not all near a plane or a
// line, and a calibration uncertainty within the limit (identifiability.h).
std::vector<Finding> identifiabilityProblems(const CalibrationResult& r, bool determined,
                                             const IdentifiabilityOptions& o) {
    std::vector<Finding> why;
    if (r.distinctOrientations < o.minOrientations)
        why.push_back(makeFinding(
            finding::kTooFewOrientations, FindingKind::Refusal,
            "The still windows hold only %zu distinct orientations (postures %.0f° or more "
            "apart), and at least %zu are needed to determine and check the fit.",
            r.distinctOrientations, o.orientationRadiusDeg, o.minOrientations));
    else if (r.orientationSpread[1] < o.minSpreadEigenvalue)
        why.push_back(makeFinding(
            finding::kOrientationsOnALine, FindingKind::Refusal,
            "The still windows' orientations lie close to one line: gravity was seen from "
            "too few sides to tell the axes' gains apart."));
    else if (r.orientationSpread[0] < o.minSpreadEigenvalue)
        why.push_back(makeFinding(
            finding::kOrientationsOnAPlane, FindingKind::Refusal,
            "The still windows' orientations lie close to one plane: the gain across it "
            "cannot be determined."));
    if (!determined)
        why.push_back(makeFinding(
            finding::kUndetermined, FindingKind::Refusal,
            "The still windows do not determine the calibration: leaving out one of their "
            "%zu orientations leaves a coefficient free.",
            r.distinctOrientations));
    else if (!(r.calibrationUncertaintyMg <= o.maxUncertaintyMg))
        why.push_back(makeFinding(
            finding::kUncertaintyTooHigh, FindingKind::Refusal,
            "The calibration is uncertain by up to %.1f mg (95 %% bound, worst direction), "
            "above the %.3g mg limit: the still windows' orientations do not pin it down.",
            r.calibrationUncertaintyMg, o.maxUncertaintyMg));
    return why;
}

// The coefficients' standard errors from the same covariance as the uncertainty: windows
// of one posture not counted as independent (identifiability.h).
std::optional<CoefficientErrors> standardErrorsOf(const CalibrationUncertainty& u) {
    if (!u.determined) return std::nullopt;
    const int p = u.parameters;
    CoefficientErrors se;
    for (int a = 0; a < 3; ++a) {
        se.offsetG[a] = std::sqrt(u.covariance[a * (p + 1)]);
        se.scale[a] = std::sqrt(u.covariance[(3 + a) * (p + 1)]);
        se.temperatureCoefficientGPerC[a] =
            p == 9 ? std::sqrt(u.covariance[(6 + a) * (p + 1)]) : 0.0;
    }
    return se;
}

void addAll(std::vector<Finding>& to, const std::vector<Finding>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

namespace {
// ||cal(m)|| of every still mean.
std::vector<double> correctedNorms(const StillPoints& p, const Coefficients& c) {
    std::vector<double> norms(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double t = p.hasTemperature() ? p.temperatureC[i] : 0.0;
        double n2 = 0;
        for (int a = 0; a < 3; ++a) {
            const double v = c.apply(a, p.meanG[i][a], t);
            n2 += v * v;
        }
        norms[i] = std::sqrt(n2);
    }
    return norms;
}
}  // namespace

NormStatistics normStatistics(const StillPoints& p, const Coefficients& c) {
    NormStatistics s;
    if (p.size() == 0) return s;
    const std::vector<double> norms = correctedNorms(p, c);
    s.meanG = std::accumulate(norms.begin(), norms.end(), 0.0) / static_cast<double>(norms.size());
    if (norms.size() > 1) {
        double ss = 0;
        for (double n : norms)
            ss += (n - s.meanG) * (n - s.meanG);
        s.sdMg = std::sqrt(ss / static_cast<double>(norms.size() - 1)) * 1000;
    }
    return s;
}

std::vector<Finding> acceptanceProblems(const Coefficients& c, double errorBeforeMg,
                                        double errorAfterMg, const CalibrationOptions& o) {
    if (!finiteCoefficients(c) || !std::isfinite(errorAfterMg))
        return {makeFinding(finding::kNotFinite, FindingKind::Refusal,
                            "The fit did not produce finite coefficients.")};
    std::vector<Finding> why;
    // As GGIR, which compares the errors rounded to 0.01 mg: a recording already
    // calibrated gets a fit at identity, not a refusal over a rounding difference.
    if (!(errorAfterMg <= errorBeforeMg + kErrorResolutionMg))
        why.push_back(
            makeFinding(finding::kErrorIncreased, FindingKind::Refusal,
                        "The calibration increases the error (%.2f mg before, %.2f mg after).",
                        errorBeforeMg, errorAfterMg));
    if (!(errorAfterMg < o.acceptErrorMg))
        why.push_back(
            makeFinding(finding::kErrorTooHigh, FindingKind::Refusal,
                        "The error after calibration, %.2f mg, is not below the %.3g mg limit.",
                        errorAfterMg, o.acceptErrorMg));
    addAll(why, implausibleCoefficients(c, o));
    return why;
}

CalibrationResult evaluateGivenCoefficients(const StillPoints& points,
                                            const GivenCoefficients& given,
                                            bool recordingHasTemperature,
                                            const CalibrationOptions& options) {
    CalibrationResult r;
    r.method = options.method;
    r.coefficientsFrom = given.source;
    r.coefficientsRecording = given.recording;
    r.coefficientsSerial = given.serial;
    r.coefficients = given.coefficients;
    r.stillWindows = points.size();
    r.temperatureAvailable = recordingHasTemperature;
    r.gates = checkGates(points, options.gates);
    r.stopReason = "coefficients given, not fitted";
    const OrientationClusters clusters =
        clusterOrientations(points.meanG, options.identifiability.orientationRadiusDeg);
    r.distinctOrientations = clusters.count();
    r.orientationSpread = clusters.spread;
    r.calibrationUncertaintyMg = given.uncertaintyMg;
    std::vector<Finding> notes;
    if (given.coefficients.usesTemperature() &&
        (!recordingHasTemperature || (points.size() > 0 && !points.hasTemperature()))) {
        // Without temperature the terms cannot be applied: what remains is the model at
        // the reference temperature.
        r.coefficients.temperatureCoefficientGPerC = {0, 0, 0};
        r.coefficients.referenceTemperatureC = std::nan("");
        notes.push_back(makeFinding(
            finding::kTemperatureTermsDropped, FindingKind::Note,
            "Their temperature terms were dropped: this recording has no temperature."));
    }
    r.temperatureUsed = r.coefficients.usesTemperature();
    std::vector<Finding> why;
    if (!finiteCoefficients(r.coefficients))
        why.push_back(
            makeFinding(finding::kNotFinite, FindingKind::Refusal, "They are not finite numbers."));
    else
        why = implausibleCoefficients(r.coefficients, options);
    for (const Finding& f : given.findings)
        (f.kind == FindingKind::Refusal ? why : notes).push_back(f);
    // Their uncertainty comes from the recording they were fitted on; this one's still
    // windows only check that they do not make it worse.
    if (std::isnan(given.uncertaintyMg))
        notes.push_back(
            makeFinding(finding::kUncertaintyUnknown, FindingKind::Warning,
                        "Their calibration uncertainty is not known (the file does not give it)."));
    else if (!(given.uncertaintyMg <= options.identifiability.maxUncertaintyMg))
        why.push_back(makeFinding(
            finding::kUncertaintyTooHigh, FindingKind::Refusal,
            "They are uncertain by up to %.1f mg (95 %% bound where they were fitted), above "
            "the %.3g mg limit.",
            given.uncertaintyMg, options.identifiability.maxUncertaintyMg));
    if (points.size() > 0) {
        r.errorBeforeMg = calibrationErrorG(points, Coefficients{}) * 1000;
        r.errorAfterMg = calibrationErrorG(points, r.coefficients) * 1000;
        r.normBefore = normStatistics(points, Coefficients{});
        r.normAfter = normStatistics(points, r.coefficients);
        if (!(r.errorAfterMg <= r.errorBeforeMg + kGivenCoefficientsToleranceMg))
            why.push_back(makeFinding(
                finding::kGivenWorse, FindingKind::Refusal,
                "They make this recording's error worse: %.2f mg before, %.2f mg after.",
                r.errorBeforeMg, r.errorAfterMg));
    } else {
        r.errorBeforeMg = r.errorAfterMg = std::nan("");
        notes.push_back(makeFinding(finding::kGivenUnchecked, FindingKind::Warning,
                                    "This recording has no still windows to check them on."));
    }
    r.accepted = why.empty();
    if (r.accepted && points.size() > 0)
        r.findings.push_back(
            makeFinding(finding::kGivenApplied, FindingKind::Verdict,
                        "Applied: coefficients from %s; the error on %zu still windows went from "
                        "%.2f mg to %.2f mg.",
                        given.source.c_str(), points.size(), r.errorBeforeMg, r.errorAfterMg));
    else if (r.accepted)
        r.findings.push_back(makeFinding(finding::kGivenApplied, FindingKind::Verdict,
                                         "Applied: coefficients from %s.", given.source.c_str()));
    else
        r.findings.push_back(makeFinding(
            finding::kGivenRefused, FindingKind::Verdict,
            "Not applied: coefficients from %s do not suit this recording.", given.source.c_str()));
    addAll(r.findings, why);
    addAll(r.findings, notes);
    return r;
}

const char* methodName(FitMethod m) {
    switch (m) {
        case FitMethod::Ggir:
            return "ggir";
        case FitMethod::Converged:
            return "converged";
        case FitMethod::Robust:
            return "robust";
    }
    return "?";
}

FitMethod parseMethod(const std::string& name) {
    for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust})
        if (name == methodName(m)) return m;
    throw Error("", "", "unknown fit method '" + name + "'", "use ggir, converged or robust");
}

double calibrationErrorG(const StillPoints& p, const Coefficients& c) {
    if (p.size() == 0) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (double n : correctedNorms(p, c))
        sum += std::fabs(n - 1);
    return sum / static_cast<double>(p.size());
}

CalibrationResult calibrate(const StillPoints& points, const CalibrationOptions& options,
                            const Progress& progress) {
    CalibrationResult r;
    r.method = options.method;
    r.stillWindows = points.size();
    r.temperatureAvailable = points.hasTemperature();
    r.errorBeforeMg = calibrationErrorG(points, Coefficients{}) * 1000;
    r.normBefore = normStatistics(points, Coefficients{});
    r.gates = checkGates(points, options.gates);
    const OrientationClusters clusters =
        clusterOrientations(points.meanG, options.identifiability.orientationRadiusDeg);
    r.distinctOrientations = clusters.count();
    r.orientationSpread = clusters.spread;
    const TemperatureDecision temperature = decideTemperature(points, options.useTemperature);

    if (!r.gates.passed()) {
        r.findings.push_back(
            makeFinding(finding::kNotCalibrated, FindingKind::Verdict,
                        "Not calibrated: the data cannot support a trustworthy fit."));
        addAll(r.findings, r.gates.problems);
        addAll(r.findings, r.gates.warnings);
        r.stopReason = "not fitted";
        return r;
    }

    fit::FitInput input{points.meanG, {}, temperature.meanC};
    if (temperature.use) {
        input.centredTemperatureC.reserve(points.size());
        for (double t : points.temperatureC)
            input.centredTemperatureC.push_back(t - temperature.meanC);
    }
    fit::FitOutcome outcome;
    switch (options.method) {
        case FitMethod::Ggir:
            outcome = fit::fitClosestPointIteration(input, true, options, progress);
            break;
        case FitMethod::Converged:
            outcome = fit::fitClosestPointIteration(input, false, options, progress);
            break;
        case FitMethod::Robust:
            outcome = fit::fitRobust(input, options, progress);
            break;
    }
    r.fitted = true;
    r.coefficients = outcome.coefficients;
    r.iterations = outcome.iterations;
    r.stopReason = outcome.stopReason;
    r.temperatureUsed = temperature.use;
    r.errorAfterMg = calibrationErrorG(points, r.coefficients) * 1000;
    r.normAfter = normStatistics(points, r.coefficients);
    const CalibrationUncertainty uncertainty =
        calibrationUncertainty(points, outcome.weights, r.coefficients, clusters);
    r.calibrationUncertaintyMg = uncertainty.boundMg;
    r.standardError = standardErrorsOf(uncertainty);

    std::vector<Finding> why =
        acceptanceProblems(r.coefficients, r.errorBeforeMg, r.errorAfterMg, options);
    addAll(why, identifiabilityProblems(r, uncertainty.determined, options.identifiability));
    r.accepted = why.empty();
    if (r.accepted) {
        r.findings.push_back(
            makeFinding(finding::kCalibrated, FindingKind::Verdict,
                        "Accepted: the error on %zu still windows fell from %.2f mg to %.2f mg "
                        "(%s fit, %d iterations); the calibration is uncertain by up to %.1f mg "
                        "(95 %% bound, worst direction, %zu orientations).",
                        points.size(), r.errorBeforeMg, r.errorAfterMg, methodName(options.method),
                        r.iterations, r.calibrationUncertaintyMg, r.distinctOrientations));
    } else {
        r.findings.push_back(
            makeFinding(finding::kRefused, FindingKind::Verdict,
                        "Refused: the fit is not trustworthy and will not be applied."));
        addAll(r.findings, why);
    }
    addAll(r.findings, r.gates.warnings);
    if (temperature.note) r.findings.push_back(*temperature.note);
    return r;
}

std::string CalibrationResult::briefReport() const {
    char buf[256];
    if (!coefficientsFrom.empty()) {
        std::string s = "coefficients from " + coefficientsFrom;
        std::snprintf(buf, sizeof buf, ", %zu still windows", stillWindows);
        s += buf;
        if (std::isfinite(errorBeforeMg)) {
            std::snprintf(buf, sizeof buf, ", error %.2f -> %.2f mg", errorBeforeMg, errorAfterMg);
            s += buf;
        }
        return s + (accepted ? ", applied" : ", not applied");
    }
    std::snprintf(buf, sizeof buf, "method %s, %zu still windows, error %.2f mg",
                  methodName(method), stillWindows, errorBeforeMg);
    std::string s = buf;
    if (fitted) {
        std::snprintf(buf, sizeof buf, " -> %.2f mg, %d iterations, uncertainty %.1f mg",
                      errorAfterMg, iterations, calibrationUncertaintyMg);
        s += buf;
    }
    s += accepted ? ", accepted" : (fitted ? ", refused" : ", not calibrated");
    return s;
}

}  // namespace accelcal
