// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/coefficient_forms.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "accelcal/coefficient_files.h"
#include "text/csv_fields.h"
#include "text/number_format.h"

namespace accelcal {
namespace {

using text::formatRoundTrip;

// A finite number, the whole text; nullopt otherwise.
std::optional<double> parseNumber(const std::string& s) {
    const std::optional<double> v = text::parseWholeNumber(s);
    return v && std::isfinite(*v) ? v : std::nullopt;
}

bool anyNonZero(const std::array<double, 3>& v) {
    return v[0] != 0 || v[1] != 0 || v[2] != 0;
}

}  // namespace

Coefficients fromInterceptForm(const InterceptForm& f) {
    Coefficients c;
    const bool temperature = anyNonZero(f.slopeTGPerC);
    for (int a = 0; a < 3; ++a) {
        c.scale[a] = f.slope[a];
        c.offsetG[a] = f.interceptG[a] / f.slope[a];  // Tref = 0: intercept = offset · slope
        c.temperatureCoefficientGPerC[a] = f.slopeTGPerC[a];
    }
    c.referenceTemperatureC = temperature ? 0.0 : std::nan("");
    return c;
}

std::string toOmconvertCalibration(const Coefficients& c) {
    const bool t = c.usesTemperature();
    std::string out;
    for (double v : c.scale)
        out += formatRoundTrip(v) + ",";
    for (double v : c.offsetG)
        out += formatRoundTrip(v) + ",";
    for (double v : c.temperatureCoefficientGPerC)
        out += formatRoundTrip(t ? v / kOmconvertTemperatureGain : 0.0) + ",";
    return out + formatRoundTrip(t ? kOmconvertTemperatureGain * c.referenceTemperatureC +
                                         kOmconvertTemperatureShiftC
                                   : 0.0);
}

std::optional<Coefficients> fromOmconvertCalibration(const std::string& text) {
    std::string s = text;
    if (const auto at = s.find("-calibration"); at != std::string::npos) s = s.substr(at + 12);
    std::vector<double> values;
    std::string token;
    auto flush = [&] {
        if (token.empty()) return true;
        const std::optional<double> v = parseNumber(token);
        token.clear();
        if (!v) return false;
        values.push_back(*v);
        return true;
    };
    for (char ch : s) {
        if (ch == ',' || ch == ';' || ch == ' ' || ch == '\t' || ch == '"' || ch == '\'' ||
            ch == '\n' || ch == '\r') {
            if (!flush()) return std::nullopt;
        } else {
            token += ch;
        }
    }
    if (!flush() || values.size() != 10) return std::nullopt;
    Coefficients c;
    for (int a = 0; a < 3; ++a) {
        c.scale[a] = values[a];
        c.offsetG[a] = values[3 + a];
        c.temperatureCoefficientGPerC[a] = values[6 + a] * kOmconvertTemperatureGain;
    }
    c.referenceTemperatureC =
        anyNonZero(c.temperatureCoefficientGPerC)
            ? (values[9] - kOmconvertTemperatureShiftC) / kOmconvertTemperatureGain
            : std::nan("");
    return c;
}

std::string toBiobankArguments(const Coefficients& c) {
    const InterceptForm f = toInterceptForm(c);
    std::string out;
    auto triple = [&](const char* option, const std::array<double, 3>& v) {
        out += std::string(out.empty() ? "" : " ") + option;
        for (double x : v)
            out += " " + formatRoundTrip(x);
    };
    triple("--calOffset", f.interceptG);
    triple("--calSlope", f.slope);
    triple("--calTemp", f.slopeTGPerC);
    return out;
}

std::optional<Coefficients> fromBiobankArguments(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;)
        words.push_back(w);
    InterceptForm f;
    bool any = false;
    for (std::size_t i = 0; i < words.size(); ++i) {
        std::array<double, 3>* target = words[i] == "--calOffset"  ? &f.interceptG
                                        : words[i] == "--calSlope" ? &f.slope
                                        : words[i] == "--calTemp"  ? &f.slopeTGPerC
                                                                   : nullptr;
        if (!target) continue;
        if (i + 3 >= words.size()) return std::nullopt;  // three numbers follow the option
        for (int a = 0; a < 3; ++a) {
            const std::optional<double> v = parseNumber(words[i + 1 + a]);
            if (!v) return std::nullopt;
            (*target)[a] = *v;
        }
        i += 3;
        any = true;
    }
    if (!any) return std::nullopt;
    return fromInterceptForm(f);
}

std::string biobankFilesCsvHeader() {
    return "fileName,calOffset,calSlope,calTemp\n";
}

std::string biobankFilesCsvRow(const std::string& fileName, const Coefficients& c) {
    const InterceptForm f = toInterceptForm(c);
    std::string row = csvField(fileName);  // pandas reads R's quoting
    for (const auto* v : {&f.interceptG, &f.slope, &f.slopeTGPerC})
        row += "," + formatRoundTrip((*v)[0]) + " " + formatRoundTrip((*v)[1]) + " " +
               formatRoundTrip((*v)[2]);
    return row + "\n";
}

nlohmann::ordered_json toActipyInfo(const Coefficients& c) {
    const InterceptForm f = toInterceptForm(c);
    nlohmann::ordered_json j;
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        j[std::string("Calib") + axis[a] + "Intercept"] = f.interceptG[a];
    for (int a = 0; a < 3; ++a)
        j[std::string("Calib") + axis[a] + "Slope"] = f.slope[a];
    for (int a = 0; a < 3; ++a)
        j[std::string("Calib") + axis[a] + "SlopeT"] = f.slopeTGPerC[a];
    return j;
}

std::optional<Coefficients> fromActipyInfo(const nlohmann::json& info) {
    if (!info.is_object() || !info.contains("CalibxIntercept")) return std::nullopt;
    InterceptForm f;
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const auto get = [&](const char* what, double fallback) {
            const std::string key = std::string("Calib") + axis[a] + what;
            return info.contains(key) && info[key].is_number() ? info[key].get<double>() : fallback;
        };
        f.interceptG[a] = get("Intercept", std::nan(""));
        f.slope[a] = get("Slope", std::nan(""));
        f.slopeTGPerC[a] = get("SlopeT", 0.0);  // absent without a temperature column
        if (!std::isfinite(f.interceptG[a]) || !std::isfinite(f.slope[a])) return std::nullopt;
    }
    return fromInterceptForm(f);
}

}  // namespace accelcal
