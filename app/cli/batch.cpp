// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "accelcal/sample_csv_writer.h"
#include "report.h"

namespace accelcal::cli {

namespace fs = std::filesystem;

namespace {

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

bool newerOrSame(const std::string& output, const std::string& input) {
    std::error_code ec1, ec2;
    const auto out = fs::last_write_time(output, ec1);
    const auto in = fs::last_write_time(input, ec2);
    return !ec1 && !ec2 && out >= in;
}

// A file is done when its result is newer than the input (and than the coefficient file
// it applied), was made with the same options, and the corrected file it called for is there.
bool upToDate(const FileOutcome& o, const PipelineOptions& options, const BatchOptions& b) {
    if (!newerOrSame(o.resultPath, o.input) || !resultMadeWith(o.resultPath, options)) return false;
    if (!options.coefficientsFile.empty() && !newerOrSame(o.resultPath, options.coefficientsFile)) return false;
    if (b.report && !newerOrSame(o.reportPath, o.input)) return false;
    if (!b.corrected) return true;
    const bool wantsCorrected = b.forceIdentity || readCoefficients(o.resultPath).accepted;
    return !wantsCorrected || newerOrSame(o.correctedPath, o.input);
}

FileOutcome processFile(const std::string& input, const PipelineOptions& options, const BatchOptions& b,
                        const Progress& progress) {
    FileOutcome o;
    o.input = input;
    o.resultPath = (fs::path(b.outDir) / resultName(input)).string();
    if (b.corrected) o.correctedPath = (fs::path(b.outDir) / correctedName(input, b.gzip)).string();
    if (b.report) o.reportPath = (fs::path(b.outDir) / reportName(input)).string();
    if (!b.force && upToDate(o, options, b)) {
        o.status = FileStatus::Skipped;
        o.record = readCoefficients(o.resultPath);
        o.record.recording = fileName(input);
        if (b.corrected && !o.record.accepted && !b.forceIdentity) o.correctedPath.clear();
        o.message = "up to date: " + o.record.qc;
        o.brief = "up to date, skipped (--force redoes it)";
        return o;
    }
    const FileCalibration c = calibrateFile(input, options, progress);
    std::string note;
    if (b.corrected) {
        if (c.result.accepted || b.forceIdentity) {
            // A second pass over the file: nothing of it is kept in memory.
            const auto reader = openRecording(input, options.read);
            writeCorrectedCsv(*reader, c.result.applied(), o.correctedPath, progress);
        } else {
            o.correctedPath.clear();
            note = " No corrected file: the calibration was refused (--force-identity writes one unchanged).";
        }
    }
    if (b.report) {
        progress.update(1, "drawing the report");
        ui::writeReportPng(c, o.reportPath);
    }
    // The result last: its presence says the file is done, corrected data and report included.
    writeFileAtomically(o.resultPath, resultToJson(c));
    o.record = recordOf(c.result, fileName(input), c.still.completeHours());
    o.status = c.result.accepted ? FileStatus::Calibrated : FileStatus::Refused;
    o.message = o.record.qc + note;
    o.brief = c.result.briefReport() + note;
    return o;
}

std::string errorLine(const std::string& input, const std::exception& e) {
    const auto* error = dynamic_cast<const Error*>(&e);
    return (error && !error->file().empty() ? "" : input + ": ") + e.what();
}

std::string number(double v, int decimals) {
    if (!std::isfinite(v)) return "";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace

const char* statusName(FileStatus s) {
    switch (s) {
        case FileStatus::Calibrated: return "calibrated";
        case FileStatus::Refused: return "refused";
        case FileStatus::Skipped: return "skipped";
        case FileStatus::Failed: return "failed";
        case FileStatus::Cancelled: return "cancelled";
    }
    return "";
}

std::string resultName(const std::string& input) { return fileName(input) + ".calibration.json"; }

std::string reportName(const std::string& input) { return fileName(input) + ".report.png"; }

std::string correctedName(const std::string& input, bool gzip) {
    return fileName(input) + (gzip ? ".corrected.csv.gz" : ".corrected.csv");
}

std::vector<FileOutcome> runBatch(const std::vector<std::string>& inputs, const PipelineOptions& options,
                                  const BatchOptions& b, ProgressLine& progress, const std::atomic<bool>& cancel) {
    const std::size_t n = inputs.size();
    std::vector<FileOutcome> outcomes(n);
    // Two inputs with one file name would write one result: the later ones fail.
    std::vector<std::string> clash(n);
    std::map<std::string, std::string> owners;
    for (std::size_t i = 0; i < n; ++i)
        if (auto [it, fresh] = owners.emplace(resultName(inputs[i]), inputs[i]); !fresh) clash[i] = it->second;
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
                                "give files with different names, or run them into different folders");
                const std::string label = std::to_string(i + 1) + "/" + std::to_string(n) + " " + fileName(inputs[i]);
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
                const std::string outputs = o.resultPath + (o.correctedPath.empty() ? "" : ", " + o.correctedPath) +
                                            (o.reportPath.empty() ? "" : ", " + o.reportPath);
                progress.print(stdout, o.input + ": " + o.brief + " -> " + outputs);
            }
        }
    };
    const int jobs = std::max(1, std::min<int>(b.jobs, static_cast<int>(n)));
    std::vector<std::thread> workers;
    for (int slot = 1; slot < jobs; ++slot) workers.emplace_back(work, slot);
    work(0);
    for (std::thread& t : workers) t.join();
    progress.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (outcomes[i].input.empty()) {  // never started: interrupted before its turn
            outcomes[i].input = inputs[i];
            outcomes[i].status = FileStatus::Cancelled;
            outcomes[i].message = "interrupted before it started";
        }
    return outcomes;
}

std::string summaryCsv(const std::vector<FileOutcome>& outcomes) {
    std::ostringstream csv;
    csv << "file,status,accepted,method,error_before_mg,error_after_mg,still_windows,considered_hours,"
           "calibration_uncertainty_mg,distinct_orientations,norm_mean_before_g,norm_mean_after_g,"
           "norm_sd_before_mg,norm_sd_after_mg,findings,coefficients_from,result,corrected,message\n";
    for (const FileOutcome& o : outcomes) {
        const bool has = o.status != FileStatus::Failed && o.status != FileStatus::Cancelled;
        const CoefficientRecord& r = o.record;
        std::string codes;
        for (const std::string& c : r.findingCodes) codes += (codes.empty() ? "" : " ") + c;
        // An undetermined fit's uncertainty is infinite: "inf", not an empty cell.
        const std::string uncertainty =
            std::isinf(r.calibrationUncertaintyMg) ? "inf" : number(r.calibrationUncertaintyMg, 2);
        csv << csvField(o.input) << ',' << statusName(o.status) << ',' << (has ? (r.accepted ? "yes" : "no") : "")
            << ',' << (has ? r.method : "") << ',' << (has ? number(r.errorBeforeMg, 3) : "") << ','
            << (has ? number(r.errorAfterMg, 3) : "") << ',' << (has ? std::to_string(r.stillWindows) : "") << ','
            << (has ? number(r.consideredHours, 2) : "") << ',' << (has ? uncertainty : "") << ','
            << (has ? std::to_string(r.distinctOrientations) : "") << ',' << (has ? number(r.normBefore.meanG, 5) : "")
            << ',' << (has ? number(r.normAfter.meanG, 5) : "") << ',' << (has ? number(r.normBefore.sdMg, 2) : "")
            << ',' << (has ? number(r.normAfter.sdMg, 2) : "") << ',' << csvField(has ? codes : "") << ','
            << csvField(has ? r.coefficientsFrom : "") << ',' << csvField(has ? o.resultPath : "") << ','
            << csvField(has ? o.correctedPath : "") << ',' << csvField(o.message) << '\n';
    }
    return csv.str();
}

std::string ggirCsv(const std::vector<FileOutcome>& outcomes) {
    std::string csv = ggirCsvHeader();
    for (const FileOutcome& o : outcomes)
        if (o.status != FileStatus::Failed && o.status != FileStatus::Cancelled) csv += ggirCsvRow(o.record);
    return csv;
}

}  // namespace accelcal::cli
