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
#include "accelcal/study_folder.h"
#include "progress_line.h"
#include "report_loader.h"

namespace accelcal::cli {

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

/// Runs every input; cancel (Ctrl-C) stops the work in progress, leaving no partial file.
std::vector<FileOutcome> runBatch(const std::vector<std::string>& inputs,
                                  const PipelineOptions& options, const BatchOptions& batch,
                                  ProgressLine& progress, const std::atomic<bool>& cancel);

/// What the tables left out, on stderr: a line per unreadable result, one for the
/// shared names, one per name GGIR could not match.
void reportTableWarnings(const StudyTables& tables, const TableOptions& options);

}  // namespace accelcal::cli
