// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/findings.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "accelcal/study_folder.h"
#include "run_in_pieces.h"

namespace accelcal {
namespace {

std::string textOf(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

double numberOf(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                                 : std::numeric_limits<double>::quiet_NaN();
}

// The codes of the findings of one kind, in their order.
std::string firstCode(const nlohmann::json& result, std::string_view kind) {
    if (!result.contains("findings") || !result["findings"].is_array()) return {};
    for (const nlohmann::json& f : result["findings"])
        if (f.is_object() && textOf(f, "kind") == kind) return textOf(f, "code");
    return {};
}

}  // namespace

std::string StudyEntry::verdict() const {
    return record.findingCodes.empty() ? std::string() : record.findingCodes.front();
}

std::string StudyEntry::recordingPath() const {
    return record.inputPath.empty() ? record.recording : record.inputPath;
}

StudyEntry readStudyEntry(const std::string& resultPath) {
    std::ifstream in(resultPath, std::ios::binary);
    if (!in) throw Error(resultPath, "", "cannot be opened");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw Error(resultPath, "", std::string("is not valid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("applied") || !j.contains("findings"))
        throw Error(resultPath, "",
                    "is not an accelcal result (it has no 'applied' or 'findings')");
    StudyEntry e;
    e.resultPath = resultPath;
    e.record = recordOfResultJson(resultPath, j);
    e.device = textOf(j, "device");
    e.startText = textOf(j, "start_time");
    e.stillHours = numberOf(j, "still_hours");
    e.refusal = firstCode(j, "refusal");
    e.warning = firstCode(j, "warning");
    if (j.contains("sphere") && j["sphere"].is_object()) {
        const nlohmann::json& s = j["sphere"];
        const char* axes[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a)
            if (s.contains(axes[a]) && s[axes[a]].is_object())
                e.sphere[a] = {numberOf(s[axes[a]], "min_g"), numberOf(s[axes[a]], "max_g")};
        if (s.contains("criterion_g") && s["criterion_g"].is_number())
            e.sphereCriterionG = s["criterion_g"].get<double>();
    }
    const auto triple = [](const nlohmann::json& o, const char* key, std::array<double, 3>& out) {
        if (o.is_object() && o.contains(key) && o[key].is_array() && o[key].size() == 3)
            for (int a = 0; a < 3; ++a)
                out[a] = o[key][a].is_number() ? o[key][a].get<double>() : std::nan("");
    };
    triple(j, "offset_g", e.found.offsetG);
    triple(j, "scale", e.found.scale);
    triple(j, "temperature_coefficient_g_per_c", e.found.temperatureCoefficientGPerC);
    e.fitted = j.value("fitted", false);
    if (j.contains("standard_error")) {
        triple(j["standard_error"], "offset_g", e.offsetSeG);
        triple(j["standard_error"], "scale", e.scaleSe);
    }
    if (j.contains("review") && j["review"].is_object()) {
        e.reviewReason = textOf(j["review"], "reason");
        e.reviewedAt = textOf(j["review"], "at");
    }
    if (j.contains("options")) {
        try {
            e.options = optionsFromJson(j["options"]);
        } catch (const Error& bad) {
            e.optionsProblem = bad.problem();  // listed; not opened as it was made
        }
    }
    return e;
}

std::string StudyEntry::reason() const {
    return refusal.empty() ? warning : refusal;
}

std::string studyHistoryFolder(const std::string& studyFolder) {
    return (std::filesystem::path(studyFolder) / ".accelcal-history").string();
}

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", "cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string nowUtc(int decimals) {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    return formatIsoDateTime(std::chrono::duration<double>(now).count(), decimals) + "Z";
}

nlohmann::ordered_json parseResult(const std::string& path, const std::string& text) {
    try {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
        if (j.is_object() && j.contains("applied") && j.contains("findings")) return j;
    } catch (const std::exception&) {
    }
    throw Error(path, "", "is not an accelcal result");
}

std::string inputPathOf(const nlohmann::ordered_json& j) {
    return j.contains("input") && j["input"].is_object() && j["input"].contains("path") &&
                   j["input"]["path"].is_string()
               ? j["input"]["path"].get<std::string>()
               : std::string();
}

}  // namespace

std::string keepInHistory(const std::string& resultPath) {
    namespace fs = std::filesystem;
    const fs::path result(resultPath);
    std::string stem = result.filename().string();
    if (stem.ends_with(kResultSuffix)) stem.resize(stem.size() - std::strlen(kResultSuffix));
    // The time to the microsecond, without colons (a name on every file system).
    std::string at = nowUtc(6);
    std::replace(at.begin(), at.end(), ':', '-');
    std::replace(at.begin(), at.end(), ' ', 'T');
    const fs::path folder = studyHistoryFolder(result.parent_path().string());
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw Error(folder.string(), "", "cannot be made: " + ec.message());
    // A name no other copy has (two in one microsecond get a count).
    const auto freeName = [&](const std::string& suffix) {
        fs::path name = folder / (stem + "." + at + suffix);
        for (int k = 2; fs::exists(name, ec); ++k)
            name = folder / (stem + "." + at + "-" + std::to_string(k) + suffix);
        return name;
    };
    const std::string text = readText(resultPath);
    const fs::path copy = freeName(".json");
    writeFileAtomically(copy.string(), text);
    // The corrected recording and the report made with it say what it said: they go
    // with it (the still-point table holds data, not coefficients, and stays).
    std::string input;
    try {
        input = inputPathOf(nlohmann::ordered_json::parse(text));
    } catch (const std::exception&) {
    }
    if (!input.empty()) {
        std::vector<std::string> outputs = {reportName(input)};
        for (CorrectedFormat format : kCorrectedFormats)
            outputs.push_back(correctedName(input, format));
        const std::string ownStem = outputStem(input);
        for (const std::string& name : outputs) {
            const fs::path made = result.parent_path() / name;
            if (!fs::is_regular_file(made, ec)) continue;
            fs::rename(made, freeName(name.substr(ownStem.size())), ec);
            if (ec)
                throw Error(made.string(), "",
                            "could not be moved into the history: " + ec.message());
        }
    }
    return copy.string();
}

void replaceStudyResult(const std::string& resultPath, const std::string& newResult,
                        const std::string& reason) {
    if (reason.find_first_not_of(" \t\r\n") == std::string::npos)
        throw Error(resultPath, "", "was not replaced: a change to a study needs its reason");
    const nlohmann::ordered_json earlier = parseResult(resultPath, readText(resultPath));
    nlohmann::ordered_json next = parseResult("the new result", newResult);
    // Never another recording's result in this one's place.
    if (inputPathOf(earlier) != inputPathOf(next))
        throw Error(resultPath, "",
                    "was not replaced: it is the result of " + inputPathOf(earlier) +
                        ", the new one of " + inputPathOf(next));
    nlohmann::ordered_json history = nlohmann::ordered_json::array();
    if (earlier.contains("review") && earlier["review"].is_object()) {
        nlohmann::ordered_json before = earlier["review"];
        if (before.contains("history") && before["history"].is_array()) history = before["history"];
        before.erase("history");
        history.push_back(before);
    }
    const std::string copy = keepInHistory(resultPath);
    next["review"] = {
        {"reason", reason}, {"at", nowUtc(3)}, {"earlier_result", copy}, {"history", history}};
    writeFileAtomically(resultPath, next.dump(2) + "\n");
}

bool reviewedByAPerson(const std::string& resultPath) {
    try {
        const nlohmann::json j = nlohmann::json::parse(readText(resultPath));
        return j.is_object() && j.contains("review");
    } catch (const std::exception&) {
        return false;
    }
}

Study readStudy(const std::string& folder, const Progress& progress, int threads) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(folder, "", "is not a folder",
                    "choose the folder accelcal-cli calibrate --out wrote");
    Study study;
    study.folder = folder;
    const std::vector<std::string> paths = resultFilesIn(folder);
    // Each piece reads every pieces-th file into its slot, so the order is the files'.
    struct Slot {
        std::optional<StudyEntry> entry;
        std::string problem;
    };
    std::vector<Slot> slots(paths.size());
    const std::size_t pieces =
        std::min<std::size_t>(std::max<std::size_t>(paths.size() / 64, 1),
                              threads > 0 ? static_cast<std::size_t>(threads)
                                          : std::max(1u, std::thread::hardware_concurrency()));
    std::atomic<std::size_t> done{0};
    runInPieces(pieces, [&](std::size_t piece) {
        for (std::size_t i = piece; i < paths.size(); i += pieces) {
            if (progress.cancel && progress.cancel->load()) return;
            try {
                slots[i].entry = readStudyEntry(paths[i]);
            } catch (const Error& e) {
                slots[i].problem = e.what();
            } catch (const std::exception& e) {  // a key of the wrong kind, say
                slots[i].problem =
                    paths[i] + ": is not an accelcal result as it reads (" + e.what() + ")";
            }
            const std::size_t n = ++done;
            if (piece == 0)
                progress.update(static_cast<double>(n) / paths.size(), "reading results");
        }
    });
    progress.checkCancel();
    for (Slot& s : slots)
        if (s.entry)
            study.entries.push_back(std::move(*s.entry));
        else
            study.unreadable.push_back(std::move(s.problem));
    return study;
}

}  // namespace accelcal
