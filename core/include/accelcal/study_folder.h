// SPDX-License-Identifier: GPL-3.0-or-later
// A study's results folder, as `accelcal-cli calibrate --out DIR` writes it and the
// desktop's study view changes it: the outputs' names, the locks runs share, and the
// tables rebuilt from every result in it (the summary, GGIR's coefficient CSV, biobank's
// files.csv), for the command line and the desktop alike.

#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/coefficient_files.h"
#include "accelcal/corrected_export.h"

namespace accelcal {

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
std::string outputStem(const std::string& input);  // <file name>.<tag>
std::string resultName(const std::string& input);
std::string correctedName(const std::string& input, CorrectedFormat format);
std::string reportName(const std::string& input);
std::string stillPointsName(const std::string& input);

/// Every result in dir (*.calibration.json) as an outcome, sorted by name; the paths of
/// those that cannot be read in unreadable.
std::vector<FileOutcome> resultsIn(const std::string& dir, std::vector<std::string>& unreadable);

// The results folder shared by runs (a Slurm array, GNU parallel, a re-run after a
// kill): each run holds a shared lock on DIR/.accelcal-run.lock while it works; the
// first run to find no other one there removes the temporary files a killed run left
// (only names of OutputFile's own pattern, older than the lock). The summary and GGIR
// CSV are rebuilt under an exclusive lock on DIR/.accelcal-tables.lock, so two runs
// finishing together never interleave them (each rebuild reads every result anyway).
class FolderLock {
public:
    enum class Kind { Run, Tables };
    /// Blocks until the lock is held. Throws Error naming the lock file when it cannot
    /// be created (a read-only folder).
    FolderLock(const std::string& dir, Kind kind);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    /// For a run's lock: the partial files of dead runs it removed.
    const std::vector<std::string>& removedPartials() const { return removed_; }

private:
    int fd_ = -1;
    std::vector<std::string> removed_;
};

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

/// True when a table of dir (the summary or GGIR's CSV, by options' names) is missing or
/// older than one of its results: a result was written since (a person's change, a run
/// killed before its tables), so the tables do not say what the results say.
bool tablesBehindResults(const std::string& dir, const TableOptions& options);

/// True when dir's GGIR CSV (by options' name) was written with rows for accepted
/// calibrations only: it has no row for a refused result it could have had a row for
/// (false when there is no such result to tell by, or no CSV).
bool ggirCsvAcceptedOnly(const std::string& dir, const TableOptions& options);
/// The same, judged on results already read (the study view's), without reading them again.
bool ggirCsvAcceptedOnly(const std::string& dir, const TableOptions& options,
                         const std::vector<FileOutcome>& results);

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

}  // namespace accelcal
