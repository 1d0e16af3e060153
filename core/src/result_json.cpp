// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/result_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "accelcal/coefficient_forms.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/option_table.h"
#include "accelcal/personal_metadata.h"
#include "accelcal/read_option_text.h"
#include "accelcal/version.h"
#include "text/utf8.h"

namespace accelcal {
namespace {

using nlohmann::ordered_json;

// Every key and string as valid UTF-8 (text.h: bytes that are not are read as
// Windows-1252), so a Latin-1 subject code or a CP1252 CSV header never stops the result.
ordered_json validUtf8(const ordered_json& j) {
    if (j.is_string()) return text::asUtf8(j.get_ref<const std::string&>());
    if (j.is_array()) {
        ordered_json out = ordered_json::array();
        for (const auto& v : j)
            out.push_back(validUtf8(v));
        return out;
    }
    if (j.is_object()) {
        ordered_json out = ordered_json::object();
        for (auto it = j.begin(); it != j.end(); ++it)
            out[text::asUtf8(it.key())] = validUtf8(it.value());
        return out;
    }
    return j;
}

ordered_json number(double v) {
    return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

ordered_json triple(const std::array<double, 3>& v) {
    return ordered_json::array({number(v[0]), number(v[1]), number(v[2])});
}

ordered_json coefficientsJson(const Coefficients& c) {
    ordered_json j;
    j["offset_g"] = triple(c.offsetG);
    j["scale"] = triple(c.scale);
    j["temperature_coefficient_g_per_c"] = triple(c.temperatureCoefficientGPerC);
    j["reference_temperature_c"] = number(c.referenceTemperatureC);
    return j;
}

ordered_json interceptJson(const Coefficients& c) {
    const InterceptForm f = toInterceptForm(c);
    ordered_json j;
    j["model"] = "cal = intercept + slope * raw + slope_t * T (actipy, biobank)";
    j["intercept_g"] = triple(f.interceptG);
    j["slope"] = triple(f.slope);
    j["slope_t_g_per_c"] = triple(f.slopeTGPerC);
    return j;
}

// What is applied, in the other tools' forms (coefficient_forms.h); omconvert's only
// for .cwa recordings, the only ones it reads, in its temperature scale.
ordered_json otherFormsJson(const Coefficients& applied, const std::string& format) {
    ordered_json j;
    j["omconvert_calibration"] =
        format == "cwa" ? ordered_json(toOmconvertCalibration(applied)) : ordered_json(nullptr);
    j["biobank_options"] = toBiobankArguments(applied);
    j["actipy_info"] = toActipyInfo(applied);
    return j;
}

ordered_json exclusionsJson(const std::vector<Exclusion>& exclusions) {
    ordered_json list = ordered_json::array();
    for (const Exclusion& e : exclusions)
        list.push_back({{"start", formatIsoDateTime(e.startS, 3)},
                        {"end", formatIsoDateTime(e.endS, 3)},
                        {"reason", e.reason}});
    return list;
}

ordered_json optionsJson(const PipelineOptions& o) {
    const ReadOptions& r = o.read;
    const CsvColumns& c = r.columns;
    ordered_json j = {
        {"units", unitsName(r.units)},
        {"columns", {c.time, c.x, c.y, c.z, c.temperature, c.noTime, c.noTemperature}},
        {"delimiter", std::string(r.delimiter ? 1 : 0, r.delimiter)},
        {"rate_hz", r.rateHz},
        {"fill_idle_sleep", r.fillIdleSleep}};
    // The numbers, under their keys, from the one table of them.
    for (const NumberOption& n : numberOptions()) {
        const double v = n.get(o);
        j[std::string(n.jsonKey)] =
            n.decimals == 0 ? ordered_json(static_cast<std::int64_t>(v)) : ordered_json(v);
    }
    j["drop_repeated"] = o.stillness.dropRepeated;
    j["ggir_windows"] = o.stillness.ggirWindows;
    j["exclusions"] = exclusionsJson(o.stillness.exclusions);
    j["method"] = methodName(o.calibration.method);
    j["use_temperature"] = o.calibration.useTemperature;
    j["orientation_radius_deg"] = o.calibration.identifiability.orientationRadiusDeg;
    j["coefficients_file"] =
        o.coefficientsFile.empty() ? ordered_json(nullptr) : ordered_json(o.coefficientsFile);
    j["pool"] = o.poolTables;
    j["any_device"] = o.anyDevice;
    return validUtf8(j);
}

// A time as the file's clock shows it: with its UTC offset when the file gives one
// (the first sample's for the start, the last's for the end), as local text otherwise.
std::string personalMetadataText(bool kept) {
    return kept ? "kept" : "left out";
}

std::string timeText(const RecordingInfo& info, double s, bool atEnd) {
    if (!std::isfinite(s)) return "";
    if (info.timeFormat == TimeFormat::ElapsedSeconds) return std::to_string(s) + " s";
    const std::optional<int> offset = atEnd ? info.lastUtcOffsetS : info.firstUtcOffsetS;
    if (offset) return formatIsoDateTime(s + *offset, 3) + formatUtcOffset(*offset);
    return formatIsoDateTime(s - (atEnd ? info.clockFoldShiftS : 0), 3);
}

}  // namespace

std::vector<std::string> resultFilesIn(const std::string& folder) {
    std::vector<std::string> paths;
    std::error_code ec;
    const std::string suffix = kResultSuffix;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            paths.push_back(it->path().string());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

std::string resultToJson(const FileCalibration& f, const ResultWriteOptions& write) {
    const CalibrationResult& r = f.result;
    const Timeline& tl = f.features.timeline;
    const PipelineOptions& o = f.options;
    ordered_json j;
    j["accelcal_version"] = ACCELCAL_VERSION;
    j["file"] = f.info.path;
    j["input"] = write.input ? identityToJson(*write.input) : ordered_json(nullptr);
    j["format"] = f.info.format;
    j["device"] = f.info.device;
    j["serial"] = f.info.serial;
    j["samples"] = tl.samples;
    j["sample_rate_hz"] = number(tl.measuredRateHz);
    j["nominal_rate_hz"] = number(f.info.nominalRateHz);
    j["header_rate_hz"] = number(f.info.headerRateHz);
    j["rate_source"] = f.info.rateSource;
    j["start_time"] = timeText(f.info, tl.firstS, false);
    j["end_time"] = timeText(f.info, tl.lastS, true);
    j["time_zone"] = f.info.timeZone;
    j["duration_h"] = number(tl.durationS() / 3600);
    j["units"] = f.info.units;
    j["temperature_available"] = f.info.hasTemperature;
    j["gaps"] = {{"count", tl.gaps.size()}, {"total_s", tl.gapTotalS}};
    j["window_s"] = f.features.windowS;
    j["threshold_mg"] = o.stillness.sdThresholdG * 1000;
    j["guard_g"] = o.stillness.meanGuardG;
    j["windows"] = f.features.windows.size();
    j["complete_windows"] = f.still.completeWindows;
    j["still_windows"] = f.still.windows.size();
    j["still_hours"] = f.still.stillHours();
    j["considered_hours"] = f.still.completeHours();
    j["repeated_windows_dropped"] = f.still.repeatedDropped;
    j["excluded_windows"] = f.still.excludedWindows;
    j["unread_windows"] = f.still.unreadWindows;
    ordered_json sphere;
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const AxisCoverage& c = r.gates.axes[a];
        const bool any = r.stillWindows > 0;
        sphere[axis[a]] = {{"min_g", any ? number(c.minG) : nullptr},
                           {"max_g", any ? number(c.maxG) : nullptr},
                           {"covered", c.covered()}};
    }
    sphere["criterion_g"] = r.gates.sphereCriterionG;
    sphere["populated"] = r.gates.populated;
    j["sphere"] = sphere;
    j["method"] = r.coefficientsFrom.empty() ? methodName(r.method) : "given";
    j["coefficients_from"] =
        r.coefficientsFrom.empty() ? ordered_json(nullptr) : ordered_json(r.coefficientsFrom);
    const auto textOrNull = [](const std::string& s) {
        return s.empty() ? ordered_json(nullptr) : ordered_json(s);
    };
    j["coefficients_recording"] = textOrNull(r.coefficientsRecording);
    j["coefficients_serial"] = textOrNull(r.coefficientsSerial);
    j["fitted"] = r.fitted;
    const ordered_json coefficients = coefficientsJson(r.coefficients);
    for (auto it = coefficients.begin(); it != coefficients.end(); ++it)
        j[it.key()] = it.value();
    if (r.standardError) {
        const CoefficientErrors& se = *r.standardError;
        j["standard_error"] = {
            {"offset_g", triple(se.offsetG)},
            {"scale", triple(se.scale)},
            {"temperature_coefficient_g_per_c",
             r.temperatureUsed ? triple(se.temperatureCoefficientGPerC) : ordered_json(nullptr)}};
    } else {
        j["standard_error"] = nullptr;
    }
    j["temperature_used"] = r.temperatureUsed;
    j["error_before_mg"] = number(r.errorBeforeMg);
    j["error_after_mg"] = number(r.errorAfterMg);
    // The seed write-up's figures: ||v|| of the still means, its mean and SD.
    j["norm_mean_before_g"] = number(r.normBefore.meanG);
    j["norm_mean_after_g"] = number(r.normAfter.meanG);
    j["norm_sd_before_mg"] = number(r.normBefore.sdMg);
    j["norm_sd_after_mg"] = number(r.normAfter.sdMg);
    j["distinct_orientations"] = r.distinctOrientations;
    j["orientation_spread"] = triple(r.orientationSpread);
    // null when unknown, or when the fit is undetermined (infinite; see "findings").
    j["calibration_uncertainty_mg"] = number(r.calibrationUncertaintyMg);
    j["iterations"] = r.iterations;
    j["stop_reason"] = r.stopReason;
    j["accepted"] = r.accepted;
    j["qc"] = r.qc();
    ordered_json findings = ordered_json::array();
    for (const Finding& x : r.findings)
        findings.push_back(
            {{"code", x.code}, {"kind", findingKindName(x.kind)}, {"sentence", x.sentence}});
    j["findings"] = findings;
    j["applied"] = coefficientsJson(r.applied());
    j["intercept_form"] = interceptJson(r.coefficients);
    j["applied_in_other_forms"] = otherFormsJson(r.applied(), f.info.format);
    j["options"] = optionsJson(o);
    j["metadata"] = metadataToWrite(f.info.metadata, write.keepPersonalMetadata);
    j["personal_metadata"] = personalMetadataText(write.keepPersonalMetadata);
    j["notes"] = recordingNotes(f.info, f.features.timeline);
    return validUtf8(j).dump(2) + "\n";
}

std::string optionsToJson(const PipelineOptions& options) {
    return optionsJson(options).dump();
}

// The inverse of optionsJson, key by key in its order.
PipelineOptions optionsFromJson(const nlohmann::json& j) {
    PipelineOptions o;
    if (!j.is_object()) throw Error("", "options", "a result's options are not an object");
    const auto wrong = [](const std::string& key) {
        return Error("", "options", "a result's option '" + key + "' is not what accelcal writes");
    };
    const auto take = [&](const char* key, auto& field) {
        if (!j.contains(key)) return;
        try {
            field = j[key].get<std::remove_reference_t<decltype(field)>>();
        } catch (const nlohmann::json::exception&) {
            throw wrong(key);
        }
    };
    ReadOptions& r = o.read;
    std::string units = unitsName(r.units);
    take("units", units);
    try {
        r.units = parseUnits(units);
    } catch (const std::exception&) {
        throw wrong("units");
    }
    if (j.contains("columns")) {
        const nlohmann::json& c = j["columns"];
        if (!c.is_array() || c.size() != 7) throw wrong("columns");
        int* numbers[] = {&r.columns.time, &r.columns.x, &r.columns.y, &r.columns.z,
                          &r.columns.temperature};
        try {
            for (int k = 0; k < 5; ++k)
                *numbers[k] = c[k].get<int>();
            r.columns.noTime = c[5].get<bool>();
            r.columns.noTemperature = c[6].get<bool>();
        } catch (const nlohmann::json::exception&) {
            throw wrong("columns");
        }
    }
    std::string delimiter;
    take("delimiter", delimiter);
    if (delimiter.size() > 1) throw wrong("delimiter");
    r.delimiter = delimiter.empty() ? 0 : delimiter[0];
    take("rate_hz", r.rateHz);
    take("fill_idle_sleep", r.fillIdleSleep);
    for (const NumberOption& n : numberOptions()) {
        if (!j.contains(n.jsonKey)) continue;
        const nlohmann::json& v = j[std::string(n.jsonKey)];
        if (!v.is_number() || !(v.get<double>() >= n.min && v.get<double>() <= n.max))
            throw wrong(std::string(n.jsonKey));
        n.set(o, v.get<double>());
    }
    take("drop_repeated", o.stillness.dropRepeated);
    take("ggir_windows", o.stillness.ggirWindows);
    if (j.contains("exclusions")) {
        if (!j["exclusions"].is_array()) throw wrong("exclusions");
        for (const nlohmann::json& e : j["exclusions"]) {
            if (!e.is_object() || !e.contains("start") || !e.contains("end") ||
                !e["start"].is_string() || !e["end"].is_string())
                throw wrong("exclusions");
            const std::optional<ParsedDateTime> start =
                parseIsoDateTime(e["start"].get<std::string>());
            const std::optional<ParsedDateTime> end = parseIsoDateTime(e["end"].get<std::string>());
            if (!start || !end || !(end->seconds > start->seconds)) throw wrong("exclusions");
            o.stillness.exclusions.push_back(
                {start->seconds, end->seconds, e.value("reason", std::string())});
        }
    }
    std::string method = methodName(o.calibration.method);
    take("method", method);
    try {
        o.calibration.method = parseMethod(method);
    } catch (const std::exception&) {
        throw wrong("method");
    }
    take("use_temperature", o.calibration.useTemperature);
    take("orientation_radius_deg", o.calibration.identifiability.orientationRadiusDeg);
    if (j.contains("coefficients_file") && !j["coefficients_file"].is_null())
        take("coefficients_file", o.coefficientsFile);
    take("pool", o.poolTables);
    take("any_device", o.anyDevice);
    return o;
}

namespace {
std::optional<ordered_json> readJson(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    try {
        return ordered_json::parse(in);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}
}  // namespace

std::optional<InputIdentity> storedIdentity(const std::string& resultPath) {
    const std::optional<ordered_json> stored = readJson(resultPath);
    InputIdentity id;
    if (!stored || !stored->is_object() || !stored->contains("input") ||
        !identityFromJson((*stored)["input"], id))
        return std::nullopt;
    return id;
}

bool resultUpToDate(const std::string& resultPath, const InputIdentity& input,
                    const PipelineOptions& options, const ResultWriteOptions& write) {
    const std::optional<ordered_json> stored = readJson(resultPath);
    if (!stored || !stored->is_object() || !stored->contains("options") ||
        !stored->contains("input"))
        return false;
    InputIdentity id;
    return identityFromJson((*stored)["input"], id) && id == input &&
           (*stored)["options"] == optionsJson(options) &&
           stored->value("personal_metadata", "") ==
               personalMetadataText(write.keepPersonalMetadata);
}

std::string simulationTruthToJson(const SimulationOptions& o, const SimulationSummary& s) {
    ordered_json j;
    j["what"] = "the truth of a recording simulated by accelcal";
    j["model"] =
        "true = (raw + offset) * scale + (T - reference_temperature) * temperature_coefficient";
    const ordered_json c = coefficientsJson(o.truth);
    for (auto it = c.begin(); it != c.end(); ++it)
        j[it.key()] = it.value();
    j["intercept_form"] = interceptJson(o.truth);
    j["accelcal_version"] = ACCELCAL_VERSION;
    j["seed"] = o.seed;
    j["days"] = o.days;
    j["rate_hz"] = o.rateHz;
    j["start_time"] = formatIsoDateTime(o.startS, 0);
    j["noise_sd_g"] = o.noiseSdG;
    j["temperature_channel"] = o.temperature;
    j["non_wear_hours_per_day"] = o.nonWearHoursPerDay;
    j["samples"] = s.samples;
    j["still_segments"] = s.stillSegments;
    j["moving_segments"] = s.movingSegments;
    j["non_wear_segments"] = s.nonWearSegments;
    j["temperature_range_c"] = {s.minTemperatureC, s.maxTemperatureC};
    return j.dump(2) + "\n";
}

}  // namespace accelcal
