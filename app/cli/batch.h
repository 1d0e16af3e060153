// SPDX-License-Identifier: GPL-3.0-or-later
// Calibrating many recordings: one worker per job takes the next file, so a failed or
// slow file never stops the others; results are written per file as they finish, and a
// summary CSV (a row per file, in the order given) and GGIR's coefficient CSV at the end.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "accelcal/coefficient_files.h"
#include "accelcal/pipeline.h"
#include "progress_line.h"

namespace accelcal::cli {

struct BatchOptions {
    std::string outDir;
    bool corrected = false;      // also write <name>.corrected.csv[.gz]
    bool gzip = false;           // ... compressed
    bool forceIdentity = false;  // write the corrected file even when the calibration is refused
    bool report = false;         // also write <name>.report.png
    bool force = false;          // redo files whose results are up to date
    int jobs = 1;
    bool quiet = false;
    std::string summaryName = "accelcal-summary.csv";
    std::string ggirName = "accelcal-ggir-coefficients.csv";
};

enum class FileStatus { Calibrated, Refused, Skipped, Failed, Cancelled };
const char* statusName(FileStatus status);  // "calibrated", "refused", ...

struct FileOutcome {
    std::string input;
    FileStatus status = FileStatus::Failed;
    CoefficientRecord record;  // set unless failed or cancelled
    std::string message;       // the error, or the QC in a line
    std::string brief;         // the result in a few words, for the terminal
    std::string resultPath, correctedPath, reportPath;
};

/// Output names for an input: <file name>.calibration.json, <file name>.corrected.csv[.gz],
/// <file name>.report.png.
std::string resultName(const std::string& input);
std::string correctedName(const std::string& input, bool gzip);
std::string reportName(const std::string& input);

/// Runs every input; cancel (Ctrl-C) stops the work in progress, leaving no partial file.
std::vector<FileOutcome> runBatch(const std::vector<std::string>& inputs, const PipelineOptions& options,
                                  const BatchOptions& batch, ProgressLine& progress, const std::atomic<bool>& cancel);

/// The summary CSV's header and rows (file, status, accepted, method, errors in mg,
/// still windows, hours, where the coefficients came from, outputs, message).
std::string summaryCsv(const std::vector<FileOutcome>& outcomes);
/// GGIR's backup.cal.coef CSV: a row for every file with coefficients.
std::string ggirCsv(const std::vector<FileOutcome>& outcomes);

}  // namespace accelcal::cli
