// SPDX-License-Identifier: GPL-3.0-or-later
// Coefficients in and out of files: accelcal's JSON result, and the CSV that GGIR takes
// as backup.cal.coef (and writes itself as data_quality_report.csv). Reading them back
// is the usual rescue for a short lab recording or a failed file: apply the coefficients
// of another recording of the same device.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "accelcal/calibration.h"

namespace accelcal {

/// What a coefficient file holds for one recording: one row of GGIR's CSV, or what an
/// accelcal result says.
struct CoefficientRecord {
    std::string source;     // the file read, and the row or key used
    std::string recording;  // the recording they were fitted on ("" when the file does not say)
    std::string inputPath;  // an accelcal result's recording, its absolute path ("" when it has none)
    Coefficients coefficients;  // the ones to apply (identity for a refused calibration)
    double errorBeforeMg = std::numeric_limits<double>::quiet_NaN();
    double errorAfterMg = std::numeric_limits<double>::quiet_NaN();
    std::size_t stillWindows = 0;
    double consideredHours = std::numeric_limits<double>::quiet_NaN();
    bool accepted = true;   // false: the calibration was refused (coefficients are identity)
    std::string method;     // "robust", ..., "given"; "" when the file does not say
    std::string coefficientsFrom;  // for a result that applied given coefficients
    std::string serial;
    std::string qc;         // the QC sentences, in one line
    std::vector<std::string> findingCodes;  // the findings' codes ("" for GGIR's CSV)
    /// The identifiability figures (NaN / 0 when the file does not give them).
    double calibrationUncertaintyMg = std::numeric_limits<double>::quiet_NaN();
    std::size_t distinctOrientations = 0;
    NormStatistics normBefore, normAfter;
};

/// The record of a calibration result: what it applies, and its figures.
CoefficientRecord recordOf(const CalibrationResult& result, const std::string& recording, double consideredHours);

/// Reads accelcal's JSON (the coefficients it applied) or a GGIR CSV. From a CSV with
/// several rows, the row whose filename is recordingName (GGIR's "meta_…RData" names
/// included); the only row when there is one. Throws Error naming the file.
CoefficientRecord readCoefficients(const std::string& path, const std::string& recordingName = {});

/// GGIR's backup.cal.coef columns, in order.
std::string ggirCsvHeader();
/// One row: the coefficients to apply, errors in g, the still windows, the hours
/// considered, whether temperature was used, the QC in one sentence.
std::string ggirCsvRow(const CoefficientRecord& record);

/// Fields of one CSV line (commas, double quotes as R writes them).
std::vector<std::string> splitCsvLine(const std::string& line);
/// A CSV field, in double quotes when it needs them.
std::string csvField(const std::string& text);

}  // namespace accelcal
