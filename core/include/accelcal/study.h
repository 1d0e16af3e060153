// SPDX-License-Identifier: GPL-3.0-or-later
// A study: the results folder `accelcal-cli calibrate --out DIR` wrote for hundreds of
// recordings, read back one entry per result so that a person can review them (the
// desktop's study view): the verdict, the figures, the device, where the coefficients
// came from, the sphere's coverage and the options each result was made with.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/coefficient_files.h"
#include "accelcal/file_calibration.h"
#include "accelcal/progress.h"

namespace accelcal {

struct StudyEntry {
    static constexpr std::array<double, 3> nan3() {
        constexpr double n = std::numeric_limits<double>::quiet_NaN();
        return {n, n, n};
    }

    std::string resultPath;
    /// The figures and the coefficients applied (coefficient_files.h): error before and
    /// after, uncertainty, serial, start, coefficients_from, findings' codes...
    CoefficientRecord record;
    std::string device;     // "Axivity AX3", "" when the result does not say
    std::string startText;  // the recording's start as the result writes it (its clock)
    double stillHours = std::numeric_limits<double>::quiet_NaN();
    /// The still means' range on each axis (NaN without still windows), and the
    /// criterion the sphere test asks each side to pass (g).
    struct AxisRange {
        double minG = std::numeric_limits<double>::quiet_NaN();
        double maxG = std::numeric_limits<double>::quiet_NaN();
    };
    std::array<AxisRange, 3> sphere;
    double sphereCriterionG = 0.3;
    /// What the result was made with, to open the recording as it was calibrated; why
    /// they cannot be read back ("" when they can: then options hold them).
    PipelineOptions options;
    std::string optionsProblem;
    std::string refusal;  // the first refusal's code ("too_short"...), "" when none
    std::string warning;  // the first warning's code, "" when none
    /// What the result found (its top-level coefficients: a refused fit's too, identity
    /// when nothing was fitted; record.coefficients is what it applies), whether a fit
    /// ran, and the standard errors of offset and scale (NaN when it gives none).
    Coefficients found;
    bool fitted = false;
    std::array<double, 3> offsetSeG = nan3(), scaleSe = nan3();
    /// A person's last review of this result (replaceStudyResult): why it was changed and
    /// when (UTC); both "" when the result is as the command line wrote it.
    std::string reviewReason, reviewedAt;

    /// The verdict's code (the first finding: "calibrated", "refused", "not_calibrated",
    /// "given_applied"...), "" when the result has none.
    std::string verdict() const;
    /// The refusal, else the warning ("" when there is neither).
    std::string reason() const;
    /// The recording: its absolute path as the result stores it, else its file name.
    std::string recordingPath() const;
};

/// Reads one result. Throws Error naming the file when it is not an accelcal result.
StudyEntry readStudyEntry(const std::string& resultPath);

struct Study {
    std::string folder;
    std::vector<StudyEntry> entries;  // in the result files' order (by name)
    /// Files named like results that could not be read, with the reason (one line each).
    std::vector<std::string> unreadable;
};

/// A person's change to a study: the earlier results are kept here, in the study's
/// folder (DIR/.accelcal-history), one file each, never listed as results.
std::string studyHistoryFolder(const std::string& studyFolder);

/// Puts the result at resultPath into the history (a copy named after it and the time),
/// and moves the corrected recording and report made with it there too; returns the
/// copy's path. Throws Error naming the file when it cannot be copied or moved.
std::string keepInHistory(const std::string& resultPath);

/// Writes newResult (a result's JSON, as resultToJson makes it) in place of the result
/// at resultPath, after keeping the earlier one in the history: the new one carries
/// "review": {"reason", "at" (UTC), "earlier_result" (the history copy), "history" (the
/// earlier reviews, oldest first)}, and replaces the earlier one in one rename. Throws
/// Error, changing nothing, when the reason is empty, the earlier result cannot be read
/// or is of another recording than newResult (their input paths differ), or newResult
/// is not a result.
void replaceStudyResult(const std::string& resultPath, const std::string& newResult,
                        const std::string& reason);

/// True when a person has reviewed the result at resultPath ("review" in it): a re-run
/// of the command line keeps it unless forced (and keeps it in the history then).
bool reviewedByAPerson(const std::string& resultPath);

/// Every result in folder (resultFilesIn), read on `threads` threads (0: the cores),
/// reporting progress and stopping on cancel (throws Cancelled). Throws Error when the
/// folder cannot be listed.
Study readStudy(const std::string& folder, const Progress& progress = {}, int threads = 0);

}  // namespace accelcal
