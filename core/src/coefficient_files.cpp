// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/coefficient_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "accelcal/coefficient_forms.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/findings.h"
#include "text/csv_fields.h"
#include "text/number_format.h"

namespace accelcal {
namespace {

double jsonNumber(const nlohmann::json& j,
                  double fallback = std::numeric_limits<double>::quiet_NaN()) {
    return j.is_number() ? j.get<double>() : fallback;
}

std::array<double, 3> jsonTriple(const nlohmann::json& j, const char* key,
                                 const std::string& path) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3)
        throw Error(path, "", std::string("the coefficients lack '") + key + "'");
    return {jsonNumber(j[key][0]), jsonNumber(j[key][1]), jsonNumber(j[key][2])};
}

// actipy's info dictionary saved as JSON (its calibration keys, CalibOK, the errors).
CoefficientRecord fromActipy(const std::string& path, const nlohmann::json& j,
                             const Coefficients& c) {
    if (j.contains("CalibOK") && j["CalibOK"].is_number() && j["CalibOK"].get<double>() == 0)
        throw Error(
            path, "",
            "actipy says its calibration failed (CalibOK 0): it did not apply these coefficients",
            "give the coefficients of a recording actipy calibrated");
    CoefficientRecord r;
    r.coefficients = c;
    if (j.contains("CalibErrorBefore(mg)")) r.errorBeforeMg = jsonNumber(j["CalibErrorBefore(mg)"]);
    if (j.contains("CalibErrorAfter(mg)")) r.errorAfterMg = jsonNumber(j["CalibErrorAfter(mg)"]);
    if (j.contains("CalibNumSamples") && j["CalibNumSamples"].is_number_unsigned())
        r.stillWindows = j["CalibNumSamples"].get<std::size_t>();
    r.source = path + " (actipy's calibration keys)";
    return r;
}

// A line of another tool's options: biobank's --calOffset/--calSlope/--calTemp, or
// omconvert's -calibration numbers.
std::optional<CoefficientRecord> fromToolOptions(const std::string& path, const std::string& text) {
    CoefficientRecord r;
    if (text.find("--cal") != std::string::npos) {
        const std::optional<Coefficients> c = fromBiobankArguments(text);
        if (!c)
            throw Error(path, "",
                        "biobank's --calOffset, --calSlope, --calTemp need three numbers each");
        r.coefficients = *c;
        r.source = path + " (biobank's options)";
        return r;
    }
    if (const std::optional<Coefficients> c = fromOmconvertCalibration(text)) {
        r.coefficients = *c;
        r.source = path + " (omconvert's -calibration)";
        return r;
    }
    return std::nullopt;
}

CoefficientRecord fromJson(const std::string& path, std::istream& in) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw Error(path, "", std::string("not valid JSON: ") + e.what());
    }
    if (const std::optional<Coefficients> actipy = fromActipyInfo(j))
        return fromActipy(path, j, *actipy);
    return recordOfResultJson(path, j);
}

}  // namespace

CoefficientRecord recordOfResultJson(const std::string& path, const nlohmann::json& j) {
    CoefficientRecord r;
    // A result file: the coefficients it applied; a bare coefficient object works too.
    const nlohmann::json& c = j.contains("applied") ? j["applied"] : j;
    r.coefficients.offsetG = jsonTriple(c, "offset_g", path);
    r.coefficients.scale = jsonTriple(c, "scale", path);
    r.coefficients.temperatureCoefficientGPerC =
        jsonTriple(c, "temperature_coefficient_g_per_c", path);
    r.coefficients.referenceTemperatureC = c.contains("reference_temperature_c")
                                               ? jsonNumber(c["reference_temperature_c"])
                                               : std::nan("");
    const auto text = [&](const char* key) {
        return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
    };
    r.recording =
        text("file").empty() ? "" : std::filesystem::path(text("file")).filename().string();
    if (j.contains("error_before_mg")) r.errorBeforeMg = jsonNumber(j["error_before_mg"]);
    if (j.contains("error_after_mg")) r.errorAfterMg = jsonNumber(j["error_after_mg"]);
    if (j.contains("still_windows") && j["still_windows"].is_number_unsigned())
        r.stillWindows = j["still_windows"].get<std::size_t>();
    if (j.contains("considered_hours")) r.consideredHours = jsonNumber(j["considered_hours"]);
    if (j.contains("accepted") && j["accepted"].is_boolean())
        r.accepted = j["accepted"].get<bool>();
    r.method = text("method");
    r.coefficientsFrom = text("coefficients_from");
    r.serial = text("serial");
    if (j.contains("input") && j["input"].is_object() && j["input"].contains("path") &&
        j["input"]["path"].is_string())
        r.inputPath = j["input"]["path"].get<std::string>();
    for (auto [key, seconds] : {std::pair{"start_time", &r.startS}, std::pair{"end_time", &r.endS}})
        if (const std::optional<ParsedDateTime> t = parseIsoDateTime(text(key)))
            *seconds = t->seconds;
    if (j.contains("qc") && j["qc"].is_array())
        for (const auto& sentence : j["qc"])
            if (sentence.is_string())
                r.qc += (r.qc.empty() ? "" : " ") + sentence.get<std::string>();
    if (j.contains("findings") && j["findings"].is_array())
        for (const auto& f : j["findings"])
            if (f.is_object() && f.contains("code") && f["code"].is_string())
                r.findingCodes.push_back(f["code"]);
    // JSON has no infinity: an undetermined fit's uncertainty is null beside "fitted": true.
    if (j.contains("calibration_uncertainty_mg"))
        r.calibrationUncertaintyMg = j["calibration_uncertainty_mg"].is_number()
                                         ? j["calibration_uncertainty_mg"].get<double>()
                                     : j.contains("fitted") && j["fitted"] == true
                                         ? std::numeric_limits<double>::infinity()
                                         : std::numeric_limits<double>::quiet_NaN();
    if (j.contains("distinct_orientations") && j["distinct_orientations"].is_number_unsigned())
        r.distinctOrientations = j["distinct_orientations"].get<std::size_t>();
    if (j.contains("norm_mean_before_g")) r.normBefore.meanG = jsonNumber(j["norm_mean_before_g"]);
    if (j.contains("norm_sd_before_mg")) r.normBefore.sdMg = jsonNumber(j["norm_sd_before_mg"]);
    if (j.contains("norm_mean_after_g")) r.normAfter.meanG = jsonNumber(j["norm_mean_after_g"]);
    if (j.contains("norm_sd_after_mg")) r.normAfter.sdMg = jsonNumber(j["norm_sd_after_mg"]);
    r.source = path + (j.contains("applied") ? " (applied coefficients)" : "");
    return r;
}

namespace {

// A number as R writes it; with a separator other than ',' the decimal mark may be a
// comma (GGIR's dec_reports = ","), which cannot be a separator there.
double csvNumber(std::string s, char separator) {
    if (s.empty() || s == "NA" || s == "NaN") return std::nan("");
    if (separator != ',') std::replace(s.begin(), s.end(), ',', '.');
    return text::parseWholeNumber(s).value_or(std::nan(""));
}

// The separator of a header line, as fread finds it: ',' unless the line, outside
// quotes, has none and has ';' or tabs (GGIR's sep_reports).
char separatorOf(const std::string& header) {
    std::size_t counts[3] = {0, 0, 0};
    const char candidates[3] = {',', ';', '\t'};
    bool inQuotes = false;
    for (char c : header) {
        if (c == '"') inQuotes = !inQuotes;
        for (int k = 0; k < 3 && !inQuotes; ++k)
            counts[k] += c == candidates[k];
    }
    if (counts[0] > 0) return ',';
    return counts[1] >= counts[2] && counts[1] > 0 ? ';' : counts[2] > 0 ? '\t' : ',';
}

// The position of the first of these column names in a header; -1 when none is there.
int columnOf(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
    for (const char* n : names)
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == n) return static_cast<int>(i);
    return -1;
}

// The row named recordingName (the only row when there is one and no name is asked).
std::size_t rowFor(const std::string& path, const std::vector<std::string>& names,
                   const std::string& recordingName) {
    std::size_t pick = 0;
    if (names.size() == 1 && recordingName.empty()) return 0;
    bool found = false;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == recordingName) {
            // Two recordings with one file name (siteA/P01.csv, siteB/P01.csv): which
            // row is whose cannot be told from the name.
            if (found)
                throw Error(path, "line " + std::to_string(i + 2),
                            "two rows are named '" + recordingName + "' (lines " +
                                std::to_string(pick + 2) + " and " + std::to_string(i + 2) +
                                "): which is this recording's cannot be told",
                            "give the accelcal JSON result of the recording instead");
            pick = i;
            found = true;
        }
    if (!found && names.size() > 1)
        throw Error(path, "",
                    "no row for '" + recordingName + "' among its " + std::to_string(names.size()) +
                        " rows",
                    "name the recording the coefficients belong to");
    return pick;
}

// biobank's files.csv (accWriteCmds): fileName and its options' values, three numbers
// a cell separated by spaces; an older meanTemp column centres the temperature on it.
CoefficientRecord fromBiobankFiles(const std::string& path, const std::vector<std::string>& header,
                                   const std::vector<std::vector<std::string>>& rows,
                                   const std::string& recordingName) {
    std::vector<std::string> names;
    const int file = columnOf(header, {"fileName"}), meanTemp = columnOf(header, {"meanTemp"});
    for (const auto& row : rows)
        names.push_back(file < static_cast<int>(row.size())
                            ? std::filesystem::path(row[file]).filename().string()
                            : "");
    const std::size_t pick = rowFor(path, names, recordingName);
    const std::vector<std::string>& row = rows[pick];
    std::string options;
    for (const char* option : {"calOffset", "calSlope", "calTemp"})
        if (const int c = columnOf(header, {option});
            c >= 0 && c < static_cast<int>(row.size()) && !row[c].empty())
            options += std::string(" --") + option + " " + row[c];
    std::optional<Coefficients> c = fromBiobankArguments(options);
    if (!c)
        throw Error(path, "line " + std::to_string(pick + 2),
                    "calOffset, calSlope, calTemp need three numbers each");
    const double centre = meanTemp >= 0 && meanTemp < static_cast<int>(row.size())
                              ? csvNumber(row[meanTemp], ',')
                              : std::nan("");
    // cal = I + S v + K (T - M) is the line of offset I / S around Tref M (read as Tref 0).
    if (std::isfinite(centre) && c->usesTemperature()) c->referenceTemperatureC = centre;
    CoefficientRecord r;
    r.coefficients = *c;
    r.recording = names[pick];
    r.source =
        path + " (biobank's files.csv, row " + std::to_string(pick + 1) + ", " + r.recording + ")";
    return r;
}

CoefficientRecord fromGgirCsv(const std::string& path, std::istream& in,
                              const std::string& recordingName) {
    std::string line;
    if (!std::getline(in, line)) throw Error(path, "", "the file is empty");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const char separator = separatorOf(line);
    const std::vector<std::string> header = splitCsvLine(line, separator);
    auto column = [&](std::initializer_list<const char*> names) { return columnOf(header, names); };
    const int file = column({"filename"});
    const int scale[3] = {column({"scale.x"}), column({"scale.y"}), column({"scale.z"})};
    const int offset[3] = {column({"offset.x"}), column({"offset.y"}), column({"offset.z"})};
    const int temp[3] = {column({"temperature.offset.x"}), column({"temperature.offset.y"}),
                         column({"temperature.offset.z"})};
    // GGIR applies a row's temperature terms around its meantempcal, and none when the
    // file has no such column. Its own data_quality_report.csv has none: its mean.temp
    // is the whole recording's mean temperature, not the fit's reference.
    const int meanTemp = column({"meantempcal"});
    const bool hasMeanTempMeanOfRecording = column({"mean.temp"}) >= 0;
    const int before = column({"cal.error.start"}), after = column({"cal.error.end"});
    const int qc = column({"QCmessage"}), serial = column({"device.serial.number"});
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) rows.push_back(splitCsvLine(line, separator));
    }
    if (rows.empty()) throw Error(path, "", "the file has a header but no coefficients");
    if (column({"fileName"}) >= 0 && column({"calOffset"}) >= 0)
        return fromBiobankFiles(path, header, rows, recordingName);
    for (int a = 0; a < 3; ++a)
        if (scale[a] < 0 || offset[a] < 0)
            throw Error(path, "line 1",
                        "no scale.x..z and offset.x..z columns: not a GGIR coefficient file");
    // GGIR names rows after its meta files: "meta_<recording>.RData".
    auto recordingOf = [&](const std::vector<std::string>& row) {
        std::string n = file >= 0 && file < static_cast<int>(row.size()) ? row[file] : "";
        if (n.rfind("meta_", 0) == 0) n = n.substr(5);
        if (n.size() > 6 && n.compare(n.size() - 6, 6, ".RData") == 0) n.resize(n.size() - 6);
        return n;
    };
    std::vector<std::string> names;
    for (const auto& row : rows)
        names.push_back(recordingOf(row));
    const std::size_t pick = rowFor(path, names, recordingName);
    const std::vector<std::string>& row = rows[pick];
    auto field = [&](int c) {
        return c >= 0 && c < static_cast<int>(row.size()) ? row[c] : std::string();
    };
    CoefficientRecord r;
    r.recording = recordingOf(row);
    auto number = [&](int c) { return csvNumber(field(c), separator); };
    bool hasTemperatureTerms = false;
    for (int a = 0; a < 3; ++a) {
        r.coefficients.scale[a] = number(scale[a]);
        r.coefficients.offsetG[a] = number(offset[a]);
        const double t = number(temp[a]);
        r.coefficients.temperatureCoefficientGPerC[a] = std::isnan(t) ? 0 : t;
        hasTemperatureTerms =
            hasTemperatureTerms || r.coefficients.temperatureCoefficientGPerC[a] != 0;
        if (!std::isfinite(r.coefficients.scale[a]) || !std::isfinite(r.coefficients.offsetG[a]))
            throw Error(path, "line " + std::to_string(pick + 2),
                        "the row's scale or offset is not a number");
    }
    if (meanTemp < 0 && hasTemperatureTerms) {
        r.coefficients.temperatureCoefficientGPerC = {0, 0, 0};
        r.notes.push_back(makeFinding(finding::kTemperatureTermsDropped, FindingKind::Note, "%s",
                                      hasMeanTempMeanOfRecording
                                          ? "Their temperature terms were left out, as GGIR leaves "
                                            "them out: the file gives mean.temp (the "
                                            "recording's mean temperature), not the fit's "
                                            "reference temperature (meantempcal)."
                                          : "Their temperature terms were left out, as GGIR leaves "
                                            "them out: the file has no meantempcal "
                                            "column to centre them on."));
    }
    r.coefficients.referenceTemperatureC = number(meanTemp);
    if (hasTemperatureTerms && meanTemp >= 0 && std::isnan(r.coefficients.referenceTemperatureC))
        throw Error(path, "line " + std::to_string(pick + 2),
                    "the row has temperature offsets but its meantempcal is not a number",
                    "GGIR would make every sample NA with it; without it the temperature terms "
                    "cannot be applied");
    r.errorBeforeMg = number(before) * 1000;
    r.errorAfterMg = number(after) * 1000;
    const double windows = number(column({"n.10sec.windows"}));
    if (windows >= 0) r.stillWindows = static_cast<std::size_t>(windows);
    r.consideredHours = number(column({"n.hours.considered"}));
    r.qc = field(qc);
    r.serial = field(serial);
    r.source = path + " (row " + std::to_string(pick + 1) +
               (r.recording.empty() ? "" : ", " + r.recording) + ")";
    return r;
}

std::string formatG(double v) {
    return std::isfinite(v) ? text::formatRoundTrip(v) : "NA";
}

}  // namespace

CoefficientRecord readCoefficients(const std::string& path, const std::string& recordingName) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, "",
                    std::filesystem::is_directory(path) ? "this is a folder, not a coefficient file"
                                                        : "cannot open the file");
    const int first = in.peek();
    in.clear();
    if (first == '{') return fromJson(path, in);
    std::string firstLine;
    std::getline(in, firstLine);
    if (const std::optional<CoefficientRecord> r = fromToolOptions(path, firstLine)) return *r;
    in.clear();
    in.seekg(0);
    return fromGgirCsv(path, in, recordingName);
}

std::string ggirCsvHeader() {
    return "filename,scale.x,scale.y,scale.z,offset.x,offset.y,offset.z,temperature.offset.x,"
           "temperature.offset.y,"
           "temperature.offset.z,meantempcal,cal.error.start,cal.error.end,n.10sec.windows,n.hours."
           "considered,"
           "use.temperature,QCmessage,device.serial.number\n";
}

bool fittedOnOwnData(const CoefficientRecord& r) {
    return r.coefficientsFrom.empty() && r.method != "given" && !r.method.empty();
}

CoefficientRecord recordOf(const CalibrationResult& result, const std::string& recording,
                           double consideredHours) {
    CoefficientRecord r;
    r.source = recording;
    r.recording = recording;
    r.coefficients = result.applied();
    r.errorBeforeMg = result.errorBeforeMg;
    r.errorAfterMg = result.errorAfterMg;
    r.stillWindows = result.stillWindows;
    r.consideredHours = consideredHours;
    r.accepted = result.accepted;
    r.method = result.coefficientsFrom.empty() ? methodName(result.method) : "given";
    r.coefficientsFrom = result.coefficientsFrom;
    for (const Finding& f : result.findings) {
        r.qc += (r.qc.empty() ? "" : " ") + f.sentence;
        r.findingCodes.push_back(f.code);
    }
    r.calibrationUncertaintyMg = result.calibrationUncertaintyMg;
    r.distinctOrientations = result.distinctOrientations;
    r.normBefore = result.normBefore;
    r.normAfter = result.normAfter;
    return r;
}

std::string ggirUnmatchableName(const std::string& name) {
    // GGIR cuts a name at "meta_" (its own meta_NAME.RData rows), wherever it appears.
    if (name.find("meta_") != std::string::npos) return "GGIR cuts a file name at 'meta_'";
    if (name.find('"') == std::string::npos) return "";
    // fread keeps the doubled quotes of a quoted field, so a name with a quote must be
    // written bare: without a separator, line break or space at its ends (fread strips
    // those of a bare field), and not starting with a quote.
    if (name.front() == '"' || name.find_first_of(",\r\n") != std::string::npos ||
        std::isspace(static_cast<unsigned char>(name.front())) ||
        std::isspace(static_cast<unsigned char>(name.back())))
        return "GGIR's reader (fread) cannot read back a file name with a double quote and a "
               "comma, a line break "
               "or a space at its ends";
    return "";
}

std::string ggirCsvRow(const CoefficientRecord& r) {
    const Coefficients& c = r.coefficients;
    const bool t = c.usesTemperature();
    std::ostringstream row;
    // Quoted, as R writes names; one with a quote in it bare, as fread reads it back.
    row << (r.recording.find('"') == std::string::npos ? quotedCsvField(r.recording) : r.recording);
    for (double v : c.scale)
        row << ',' << formatG(v);
    for (double v : c.offsetG)
        row << ',' << formatG(v);
    for (double v : c.temperatureCoefficientGPerC)
        row << ',' << formatG(t ? v : 0.0);
    // Always a number: GGIR adds (T - meantempcal) / (1 / temperature.offset) whenever the
    // data have a temperature column, and an NA there makes every sample NA. With zero
    // offsets the term is (T - c) / Inf = 0 for any finite c: 0 then.
    const double meantempcal = t ? c.referenceTemperatureC : 0.0;
    row << ',' << formatG(meantempcal) << ',' << formatG(r.errorBeforeMg / 1000) << ','
        << formatG(r.errorAfterMg / 1000) << ',' << r.stillWindows << ','
        << formatG(r.consideredHours) << ',' << (t ? "TRUE" : "FALSE") << ','
        << quotedCsvField(r.qc) << ',' << quotedCsvField(r.serial) << '\n';
    return row.str();
}

}  // namespace accelcal
