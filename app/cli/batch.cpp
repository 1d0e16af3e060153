// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "accelcal/coefficient_forms.h"
#include "accelcal/corrected_export.h"
#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "accelcal/still_point_tables.h"
#include "accelcal/study.h"
#include "text/csv_fields.h"

namespace accelcal::cli {

namespace fs = std::filesystem;

namespace {

std::string fileName(const std::string& path) {
    return fs::path(path).filename().string();
}

bool newerOrSame(const std::string& output, const std::string& input) {
    std::error_code ec1, ec2;
    const auto out = fs::last_write_time(output, ec1);
    const auto in = fs::last_write_time(input, ec2);
    return !ec1 && !ec2 && out >= in;
}

bool exists(const std::string& path) {
    std::error_code ec;
    return fs::exists(path, ec);
}

// A file is done when its result is of this very recording (input_identity.h) and these
// options, newer than the coefficient file it applied, and the corrected file and report
// it called for are there (they are written before the result, and removed when the
// result could not be).
bool upToDate(const FileOutcome& o, const InputIdentity& input, const PipelineOptions& options,
              const BatchOptions& b) {
    ResultWriteOptions write;
    write.keepPersonalMetadata = b.keepPersonalMetadata;
    if (!resultUpToDate(o.resultPath, input, options, write)) return false;
    if (!options.coefficientsFile.empty() && !newerOrSame(o.resultPath, options.coefficientsFile))
        return false;
    for (const std::string& table : options.poolTables)
        if (!newerOrSame(o.resultPath, table)) return false;
    if (b.report && !exists(o.reportPath)) return false;
    if (b.stillPoints && !exists(o.stillPointsPath)) return false;
    if (!b.corrected) return true;
    const bool wantsCorrected = b.forceIdentity || readCoefficients(o.resultPath).accepted;
    return !wantsCorrected || exists(o.correctedPath);
}

FileOutcome processFile(const std::string& input, const PipelineOptions& options,
                        const BatchOptions& b, const Progress& progress) {
    FileOutcome o;
    o.input = input;
    o.resultPath = (fs::path(b.outDir) / resultName(input)).string();
    if (b.corrected)
        o.correctedPath = (fs::path(b.outDir) / correctedName(input, b.correctedFormat)).string();
    if (b.report) o.reportPath = (fs::path(b.outDir) / reportName(input)).string();
    if (b.stillPoints) o.stillPointsPath = (fs::path(b.outDir) / stillPointsName(input)).string();
    const InputIdentity identity = identifyInput(input);
    // Two paths with one name tag (1 in 4 billion): never write over the other's result.
    if (const auto stored = storedIdentity(o.resultPath); stored && stored->path != identity.path)
        throw Error(
            input, "",
            "its result's name " + o.resultPath + " is taken by the result of " + stored->path,
            "run it into another --out folder");
    // The stored result stands: this run reports it.
    const auto keep = [&](const std::string& why, std::string brief) {
        o.status = FileStatus::Skipped;
        o.record = readCoefficients(o.resultPath);
        o.record.recording = fileName(input);
        if (b.corrected && !o.record.accepted && !b.forceIdentity) o.correctedPath.clear();
        o.message = why + ": " + o.record.qc;
        o.brief = std::move(brief);
        return o;
    };
    // A person's review (the study view's Save to study) is kept over these options; when
    // the recording changed or --force redoes it, the reviewed result goes to the history.
    if (reviewedByAPerson(o.resultPath)) {
        const std::optional<InputIdentity> stored = storedIdentity(o.resultPath);
        if (!b.force && stored && *stored == identity) {
            keep("reviewed by a person, kept",
                 "reviewed by a person, kept (--force redoes it; the review stays in the "
                 "study's history)");
            // Saving the review moved the corrected file made before it to the history:
            // the person's coefficients are applied now, as a fit's would be.
            if (!o.correctedPath.empty() && !exists(o.correctedPath)) {
                const auto reader = openRecording(input, options.read);
                writeCorrected(*reader, o.record.coefficients, o.correctedPath, progress,
                               options.read.threads);
            }
            if (b.report && !exists(o.reportPath)) {
                o.reportPath.clear();
                o.brief +=
                    "; no report: a reviewed result's report is drawn in the desktop "
                    "application";
            }
            return o;
        }
        keepInHistory(o.resultPath);
    }
    // True when --force or a changed recording redoes a reviewed result (kept above).
    const bool reviewedBefore = reviewedByAPerson(o.resultPath);
    if (!b.force && upToDate(o, identity, options, b))
        return keep("up to date", "up to date, skipped (--force redoes it)");
    const FileCalibration c = calibrateFile(input, options, progress);
    std::string note;
    if (b.corrected) {
        if (c.result.accepted || b.forceIdentity) {
            // A second pass over the file: nothing of it is kept in memory.
            const auto reader = openRecording(input, options.read);
            writeCorrected(*reader, c.result.applied(), o.correctedPath, progress,
                           options.read.threads);
        } else {
            o.correctedPath.clear();
            std::error_code ec;
            fs::remove((fs::path(b.outDir) / correctedName(input, b.correctedFormat)),
                       ec);  // an earlier run's, now refused
            note =
                " No corrected file: the calibration was refused (--force-identity writes one "
                "unchanged).";
        }
    }
    if (b.report) {
        progress.update(1, "drawing the report");
        b.report->write(c, o.reportPath);
    }
    if (b.stillPoints) writeFileAtomically(o.stillPointsPath, stillPointTableCsv(c));
    // The result last: its presence says the file is done, corrected data and report included.
    ResultWriteOptions write;
    write.keepPersonalMetadata = b.keepPersonalMetadata;
    write.input = identity;
    // No output may stand without its result: the next run would take it as done.
    const auto removeOutputs = [&](std::string& removed) {
        std::error_code ec;
        int count = 0;
        for (const std::string& path : {o.correctedPath, o.reportPath, o.stillPointsPath})
            if (!path.empty() && fs::remove(path, ec)) removed += (count++ ? " and " : "") + path;
        return count;
    };
    // A person saved a review while this run calibrated: theirs stands.
    if (!reviewedBefore && reviewedByAPerson(o.resultPath)) {
        std::string removed;
        removeOutputs(removed);
        throw Error(o.resultPath, "",
                    "was reviewed by a person while this run calibrated the recording: the "
                    "review is kept, and nothing of this run",
                    "run it again to report the reviewed result");
    }
    try {
        writeFileAtomically(o.resultPath, resultToJson(c, write));
    } catch (const Error& e) {
        std::string removed;
        const int count = removeOutputs(removed);
        throw Error(
            e.file(), e.where(), e.problem(),
            (count == 0 ? "nothing was kept for " + input
                        : removed + (count == 1 ? " was" : " were") +
                              " removed with it, so that nothing of " + input + " is kept") +
                "; free some space or choose another folder");
    }
    o.record = recordOf(c.result, fileName(input), c.still.completeHours());
    o.record.serial = c.info.serial;
    o.status = c.result.accepted ? FileStatus::Calibrated : FileStatus::Refused;
    o.message = o.record.qc + note;
    o.brief = c.result.briefReport() + note;
    return o;
}

std::string errorLine(const std::string& input, const std::exception& e) {
    const auto* error = dynamic_cast<const Error*>(&e);
    return (error && !error->file().empty() ? "" : input + ": ") + e.what();
}

}  // namespace

std::vector<FileOutcome> runBatch(const std::vector<std::string>& inputs,
                                  const PipelineOptions& options, const BatchOptions& b,
                                  ProgressLine& progress, const std::atomic<bool>& cancel) {
    const std::size_t n = inputs.size();
    std::vector<FileOutcome> outcomes(n);
    // Two inputs with one output name (a tag collision: one path given twice is run once)
    // would write one result: the later ones fail.
    std::vector<std::string> clash(n);
    std::map<std::string, std::string> owners;
    for (std::size_t i = 0; i < n; ++i)
        if (auto [it, fresh] = owners.emplace(resultName(inputs[i]), inputs[i]); !fresh)
            clash[i] = it->second;
    std::atomic<std::size_t> next{0}, done{0};
    progress.setCounts(0, n);
    auto work = [&](int slot) {
        while (!cancel) {
            const std::size_t i = next++;
            if (i >= n) break;
            FileOutcome& o = outcomes[i];
            o.input = inputs[i];
            try {
                if (!clash[i].empty())
                    throw Error(inputs[i], "", "its result would overwrite that of " + clash[i],
                                "run them into different folders");
                const std::string label =
                    std::to_string(i + 1) + "/" + std::to_string(n) + " " + fileName(inputs[i]);
                o = processFile(inputs[i], options, b, progress.task(slot, label, &cancel));
            } catch (const Cancelled&) {
                o.status = FileStatus::Cancelled;
                o.message = "interrupted: nothing written for it";
            } catch (const std::exception& e) {
                o.status = FileStatus::Failed;
                o.message = errorLine(inputs[i], e);
            }
            progress.taskDone(slot);
            progress.setCounts(++done, n);
            if (o.status == FileStatus::Failed) {
                progress.print(stderr, "accelcal-cli: error: " + o.message);
            } else if (!b.quiet && o.status != FileStatus::Cancelled) {
                const std::string outputs =
                    o.resultPath + (o.correctedPath.empty() ? "" : ", " + o.correctedPath) +
                    (o.reportPath.empty() ? "" : ", " + o.reportPath) +
                    (o.stillPointsPath.empty() ? "" : ", " + o.stillPointsPath);
                progress.print(stdout, o.input + ": " + o.brief + " -> " + outputs);
            }
        }
    };
    const int jobs = std::max(1, std::min<int>(b.jobs, static_cast<int>(n)));
    std::vector<std::thread> workers;
    for (int slot = 1; slot < jobs; ++slot)
        workers.emplace_back(work, slot);
    work(0);
    for (std::thread& t : workers)
        t.join();
    progress.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (outcomes[i].input.empty()) {  // never started: interrupted before its turn
            outcomes[i].input = inputs[i];
            outcomes[i].status = FileStatus::Cancelled;
            outcomes[i].message = "interrupted before it started";
        }
    return outcomes;
}

void reportTableWarnings(const StudyTables& tables, const TableOptions& options) {
    for (const std::string& path : tables.unreadable)
        std::fprintf(stderr,
                     "accelcal-cli: warning: %s: is not a readable accelcal result; the summary "
                     "leaves it out\n",
                     path.c_str());
    for (const auto& [name, why] : tables.unmatchableNames)
        std::fprintf(
            stderr,
            "accelcal-cli: warning: %s has no row for %s: %s (GGIR fits it itself; rename the file "
            "to give GGIR its coefficients)\n",
            options.ggirName.c_str(), name.c_str(), why.c_str());
    if (tables.sharedNames.empty()) return;
    std::string names;
    for (const std::string& n : tables.sharedNames)
        names += (names.empty() ? "" : ", ") + n;
    std::fprintf(stderr,
                 "accelcal-cli: warning: %s has no row for %s: several recordings have that file "
                 "name and GGIR "
                 "picks a row by name alone (GGIR fits them itself; the summary and the JSON "
                 "results have them)\n",
                 options.ggirName.c_str(), names.c_str());
}

}  // namespace accelcal::cli
