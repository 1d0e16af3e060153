// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/calibration.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numeric>

#include "accelcal/error.h"
#include "fit/fits.h"

namespace accelcal {
namespace {

const char* const kAxis[3] = {"x", "y", "z"};

std::string sentence(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string sentence(const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

struct TemperatureDecision {
    bool use = false;
    double meanC = std::numeric_limits<double>::quiet_NaN();
    std::string note;  // why not, when it is available but not used
};

// GGIR's rule, applied to the still windows the fit uses: temperature is off when it
// barely varies (SD < 0.01 °C: the terms cannot be estimated) or is implausible (> 120).
TemperatureDecision decideTemperature(const StillPoints& p, bool wanted) {
    TemperatureDecision d;
    if (!p.hasTemperature() || p.size() < 2) return d;
    double sum = 0;
    for (double t : p.temperatureC) {
        if (!std::isfinite(t)) {
            d.note = "Temperature was not used: some still windows have no temperature.";
            return d;
        }
        sum += t;
    }
    d.meanC = sum / static_cast<double>(p.size());
    double ss = 0;
    for (double t : p.temperatureC) ss += (t - d.meanC) * (t - d.meanC);
    const double sd = std::sqrt(ss / static_cast<double>(p.size() - 1));
    if (!wanted) {
        d.note = "Temperature was not used: switched off.";
    } else if (sd < 0.01) {
        d.note = "Temperature was not used: it varies by less than 0.01 °C across the still "
                 "windows.";
    } else if (d.meanC > 120) {
        d.note = sentence("Temperature was not used: its mean, %.1f °C, is not plausible.",
                          d.meanC);
    } else {
        d.use = true;
    }
    return d;
}

}  // namespace

namespace {

// The bounds any applied coefficients must keep (omconvert's checks).
std::vector<std::string> implausibleCoefficients(const Coefficients& c, const CalibrationOptions& o) {
    std::vector<std::string> why;
    for (int a = 0; a < 3; ++a) {
        if (!(std::fabs(c.scale[a] - 1) < o.maxScaleDeviation))
            why.push_back(sentence("The %s gain, %.4g, is implausible: it is %.0f%% or more "
                                   "from 1.",
                                   kAxis[a], c.scale[a], o.maxScaleDeviation * 100));
        if (!(std::fabs(c.offsetG[a]) < o.maxOffsetG))
            why.push_back(sentence("The %s offset, %.4g g, is implausible: beyond ±%.2g g.",
                                   kAxis[a], c.offsetG[a], o.maxOffsetG));
        if (!(std::fabs(c.temperatureCoefficientGPerC[a]) < o.maxTemperatureCoefficientGPerC))
            why.push_back(sentence("The %s temperature slope, %.3g g/°C, is implausible: "
                                   "beyond ±%.2g g/°C.",
                                   kAxis[a], c.temperatureCoefficientGPerC[a],
                                   o.maxTemperatureCoefficientGPerC));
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

}  // namespace

std::vector<std::string> acceptanceProblems(const Coefficients& c, double errorBeforeMg,
                                            double errorAfterMg, const CalibrationOptions& o) {
    if (!finiteCoefficients(c) || !std::isfinite(errorAfterMg))
        return {"The fit did not produce finite coefficients."};
    std::vector<std::string> why;
    // As GGIR, which compares the errors rounded to 0.01 mg: a recording already
    // calibrated gets a fit at identity, not a refusal over a rounding difference.
    if (!(errorAfterMg <= errorBeforeMg + kErrorResolutionMg))
        why.push_back(sentence("The calibration increases the error (%.2f mg before, "
                               "%.2f mg after).",
                               errorBeforeMg, errorAfterMg));
    if (!(errorAfterMg < o.acceptErrorMg))
        why.push_back(sentence("The error after calibration, %.2f mg, is not below the "
                               "%.3g mg limit.",
                               errorAfterMg, o.acceptErrorMg));
    const std::vector<std::string> bounds = implausibleCoefficients(c, o);
    why.insert(why.end(), bounds.begin(), bounds.end());
    return why;
}

CalibrationResult evaluateGivenCoefficients(const StillPoints& points, const Coefficients& given,
                                            const std::string& source, bool recordingHasTemperature,
                                            const CalibrationOptions& options) {
    CalibrationResult r;
    r.method = options.method;
    r.coefficientsFrom = source;
    r.coefficients = given;
    r.stillWindows = points.size();
    r.temperatureAvailable = recordingHasTemperature;
    r.gates = checkGates(points, options.gates);
    r.stopReason = "coefficients given, not fitted";
    std::string note;
    if (given.usesTemperature() && (!recordingHasTemperature || (points.size() > 0 && !points.hasTemperature()))) {
        // Without temperature the terms cannot be applied: what remains is the model at
        // the reference temperature.
        r.coefficients.temperatureCoefficientGPerC = {0, 0, 0};
        r.coefficients.referenceTemperatureC = std::nan("");
        note = "Their temperature terms were dropped: this recording has no temperature.";
    }
    r.temperatureUsed = r.coefficients.usesTemperature();
    std::vector<std::string> why;
    if (!finiteCoefficients(r.coefficients)) why.push_back("They are not finite numbers.");
    else why = implausibleCoefficients(r.coefficients, options);
    if (points.size() > 0) {
        r.errorBeforeMg = calibrationErrorG(points, Coefficients{}) * 1000;
        r.errorAfterMg = calibrationErrorG(points, r.coefficients) * 1000;
        if (!(r.errorAfterMg <= r.errorBeforeMg + kGivenCoefficientsToleranceMg))
            why.push_back(sentence("They make this recording's error worse: %.2f mg before, %.2f mg after.",
                                   r.errorBeforeMg, r.errorAfterMg));
    } else {
        r.errorBeforeMg = r.errorAfterMg = std::nan("");
    }
    r.accepted = why.empty();
    if (r.accepted && points.size() > 0)
        r.qc.push_back(sentence("Applied: coefficients from %s; the error on %zu still windows went from %.2f mg "
                                "to %.2f mg.",
                                source.c_str(), points.size(), r.errorBeforeMg, r.errorAfterMg));
    else if (r.accepted)
        r.qc.push_back("Applied: coefficients from " + source +
                       " (this recording has no still windows to check them on).");
    else
        r.qc.push_back("Not applied: coefficients from " + source + " do not suit this recording.");
    r.qc.insert(r.qc.end(), why.begin(), why.end());
    if (!note.empty()) r.qc.push_back(note);
    return r;
}

const char* methodName(FitMethod m) {
    switch (m) {
        case FitMethod::Ggir: return "ggir";
        case FitMethod::Converged: return "converged";
        case FitMethod::Robust: return "robust";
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
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double t = p.hasTemperature() ? p.temperatureC[i] : 0.0;
        double n2 = 0;
        for (int a = 0; a < 3; ++a) {
            const double v = c.apply(a, p.meanG[i][a], t);
            n2 += v * v;
        }
        sum += std::fabs(std::sqrt(n2) - 1);
    }
    return sum / static_cast<double>(p.size());
}

CalibrationResult calibrate(const StillPoints& points, const CalibrationOptions& options) {
    CalibrationResult r;
    r.method = options.method;
    r.stillWindows = points.size();
    r.temperatureAvailable = points.hasTemperature();
    r.errorBeforeMg = calibrationErrorG(points, Coefficients{}) * 1000;
    r.gates = checkGates(points, options.gates);
    const TemperatureDecision temperature = decideTemperature(points, options.useTemperature);

    if (!r.gates.passed()) {
        r.qc.push_back("Not calibrated: the data cannot support a trustworthy fit.");
        r.qc.insert(r.qc.end(), r.gates.problems.begin(), r.gates.problems.end());
        r.qc.insert(r.qc.end(), r.gates.warnings.begin(), r.gates.warnings.end());
        r.stopReason = "not fitted";
        return r;
    }

    fit::FitInput input{points.meanG, {}, temperature.meanC};
    if (temperature.use) {
        input.centredTemperatureC.reserve(points.size());
        for (double t : points.temperatureC) input.centredTemperatureC.push_back(t - temperature.meanC);
    }
    fit::FitOutcome outcome;
    switch (options.method) {
        case FitMethod::Ggir: outcome = fit::fitClosestPointIteration(input, true, options); break;
        case FitMethod::Converged:
            outcome = fit::fitClosestPointIteration(input, false, options);
            break;
        case FitMethod::Robust: outcome = fit::fitRobust(input, options); break;
    }
    r.fitted = true;
    r.coefficients = outcome.coefficients;
    r.standardError = outcome.standardError;
    r.iterations = outcome.iterations;
    r.stopReason = outcome.stopReason;
    r.temperatureUsed = temperature.use;
    r.errorAfterMg = calibrationErrorG(points, r.coefficients) * 1000;

    const std::vector<std::string> why =
        acceptanceProblems(r.coefficients, r.errorBeforeMg, r.errorAfterMg, options);
    r.accepted = why.empty();
    if (r.accepted) {
        r.qc.push_back(sentence("Accepted: the error on %zu still windows fell from %.2f mg to "
                                "%.2f mg (%s fit, %d iterations).",
                                points.size(), r.errorBeforeMg, r.errorAfterMg,
                                methodName(options.method), r.iterations));
    } else {
        r.qc.push_back("Refused: the fit is not trustworthy and will not be applied.");
        r.qc.insert(r.qc.end(), why.begin(), why.end());
    }
    r.qc.insert(r.qc.end(), r.gates.warnings.begin(), r.gates.warnings.end());
    if (!temperature.note.empty()) r.qc.push_back(temperature.note);
    return r;
}

std::string CalibrationResult::briefReport() const {
    if (!coefficientsFrom.empty()) {
        std::string s = "coefficients from " + coefficientsFrom + sentence(", %zu still windows", stillWindows);
        if (std::isfinite(errorBeforeMg)) s += sentence(", error %.2f -> %.2f mg", errorBeforeMg, errorAfterMg);
        return s + (accepted ? ", applied" : ", not applied");
    }
    std::string s = sentence("method %s, %zu still windows, error %.2f mg", methodName(method),
                             stillWindows, errorBeforeMg);
    if (fitted) s += sentence(" -> %.2f mg, %d iterations", errorAfterMg, iterations);
    s += accepted ? ", accepted" : (fitted ? ", refused" : ", not calibrated");
    return s;
}

}  // namespace accelcal
