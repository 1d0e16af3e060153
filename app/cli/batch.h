// SPDX-License-Identifier: GPL-3.0-or-later
// Calibrating many recordings: one worker per job takes the next file, so a failed or
// slow file never stops the others; results are written per file as they finish, and
// the summary CSV and GGIR's coefficient CSV are rebuilt from every result in the folder
// at the end (also after Ctrl-C), so a run over part of a study never loses a row.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "accelcal/coefficient_files.h"
#include "accelcal/corrected_export.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "progress_line.h"
#include "report_loader.h"

namespace accelcal::cli {

/// The study tables rebuilt in the output folder, and what the GGIR CSV holds.
struct TableOptions {
    std::string summaryName = "accelcal-summary.csv";
    std::string ggirName = "accelcal-ggir-coefficients.csv";
    /// biobank's files.csv for its accWriteCmds: the accepted calibrations by path.
    std::string biobankName = "accelcal-biobank-files.csv";
    /// Rows for accepted calibrations only: GGIR then fits the refused files itself
    /// (an identity row would make it skip its own calibration).
    bool ggirAcceptedOnly = false;
};

struct BatchOptions {
    std::string outDir;
    bool corrected = false;  // also write <name>.corrected.csv[.gz|.npy]
    CorrectedFormat correctedFormat = CorrectedFormat::Csv;
    bool forceIdentity = false;  // write the corrected file even when the calibration is refused
    const ReportWriter* report = nullptr;  // also write <name>.report.png with it
    bool stillPoints = false;           // also write <name>.still-points.csv (still_point_tables.h)
    bool force = false;                 // redo files whose results are up to date
    bool keepPersonalMetadata = false;  // personal_metadata.h
    int jobs = 1;
    bool quiet = false;
    TableOptions tables;
};

// Skipped: up to date; NotRecording: a folder's file that is not a recording (skipped too).
enum class FileStatus { Calibrated, Refused, Skipped, Failed, Cancelled, NotRecording };
const char* statusName(FileStatus status);  // "calibrated", "refused", ...

struct FileOutcome {
    std::string input;
    FileStatus status = FileStatus::Failed;
    CoefficientRecord record;  // set unless failed or cancelled
    std::string message;       // the error, or the QC in a line
    std::string brief;         // the result in a few words, for the terminal
    std::string resultPath, correctedPath, reportPath, stillPointsPath;
};

/// Output names for an input: <file name>.<tag>.calibration.json, .corrected.csv[.gz],
/// .report.png, where tag is 8 hex digits of the input's absolute path (pathTag): two
/// recordings with one file name (siteA/P01.csv, siteB/P01.csv) get their own outputs
/// in every run, split or concurrent.
std::string resultName(const std::string& input);
std::string correctedName(const std::string& input, CorrectedFormat format);
std::string reportName(const std::string& input);
std::string stillPointsName(const std::string& input);

/// Runs every input; cancel (Ctrl-C) stops the work in progress, leaving no partial file.
std::vector<FileOutcome> runBatch(const std::vector<std::string>& inputs,
                                  const PipelineOptions& options, const BatchOptions& batch,
                                  ProgressLine& progress, const std::atomic<bool>& cancel);

/// Every result in dir (*.calibration.json) as an outcome, sorted by name; the paths of
/// those that cannot be read in unreadable.
std::vector<FileOutcome> resultsIn(const std::string& dir, std::vector<std::string>& unreadable);

/// The summary and the GGIR CSV of dir, rebuilt from every result in it. The summary: a
/// row for each of this run's outcomes (in the order given; with an earlier result's
/// figures when the file failed or was interrupted this time and that result stands),
/// then a row for each other result. The GGIR CSV: every result, in file-name order.
/// Written atomically, under dir's tables lock. Throws Error when a table cannot be
/// written.
struct StudyTables {
    std::size_t rows = 0;
    std::vector<std::string> unreadable;   // results that could not be read: left out
    std::vector<std::string> sharedNames;  // file names of several recordings: no GGIR row
    /// File names GGIR could not match (ggirUnmatchableName), with why: no GGIR row.
    std::vector<std::pair<std::string, std::string>> unmatchableNames;
};
StudyTables writeStudyTables(const std::string& dir, const std::vector<FileOutcome>& thisRun,
                             const TableOptions& options);

/// What the tables left out, on stderr: a line per unreadable result, one for the
/// shared names, one per name GGIR could not match.
void reportTableWarnings(const StudyTables& tables, const TableOptions& options);

/// The summary CSV's header and rows (file, status, accepted, method, errors in mg,
/// still windows, hours, where the coefficients came from, outputs, message).
std::string summaryCsv(const std::vector<FileOutcome>& outcomes);
/// GGIR's backup.cal.coef CSV: a row for every file with coefficients (accepted ones
/// only when acceptedOnly) whose file name no other recording in outcomes has and GGIR
/// can match.
std::string ggirCsv(const std::vector<FileOutcome>& outcomes, bool acceptedOnly);
/// biobank's files.csv: a row for every accepted calibration whose recording's path the
/// result knows (biobank fits the others itself).
std::string biobankFilesCsv(const std::vector<FileOutcome>& outcomes);

}  // namespace accelcal::cli
