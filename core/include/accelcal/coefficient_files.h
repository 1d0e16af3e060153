// SPDX-License-Identifier: GPL-3.0-or-later
// Coefficients in and out of files: accelcal's JSON result, and the CSV that GGIR takes
// as backup.cal.coef (and writes itself as data_quality_report.csv). Reading them back
// is the usual rescue for a short lab recording or a failed file: apply the coefficients
// of another recording of the same device.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "accelcal/calibration.h"

namespace accelcal {

/// What a coefficient file holds for one recording: one row of GGIR's CSV, or what an
/// accelcal result says.
struct CoefficientRecord {
    std::string source;     // the file read, and the row or key used
    std::string recording;  // the recording they were fitted on ("" when the file does not say)
    std::string
        inputPath;  // an accelcal result's recording, its absolute path ("" when it has none)
    Coefficients coefficients;  // the ones to apply (identity for a refused calibration)
    double errorBeforeMg = std::numeric_limits<double>::quiet_NaN();
    double errorAfterMg = std::numeric_limits<double>::quiet_NaN();
    std::size_t stillWindows = 0;
    double consideredHours = std::numeric_limits<double>::quiet_NaN();
    bool accepted = true;          // false: the calibration was refused (coefficients are identity)
    std::string method;            // "robust", ..., "given"; "" when the file does not say
    std::string coefficientsFrom;  // for a result that applied given coefficients
    std::string serial;
    /// The recording's first and last sample (UTC when its clock had a zone; NaN when
    /// the file does not say: GGIR's CSV, elapsed-time recordings).
    double startS = std::numeric_limits<double>::quiet_NaN();
    double endS = std::numeric_limits<double>::quiet_NaN();
    std::string qc;                         // the QC sentences, in one line
    std::vector<std::string> findingCodes;  // the findings' codes ("" for GGIR's CSV)
    /// What reading them changed, to pass on to the result (temperature terms left out).
    std::vector<Finding> notes;
    /// The identifiability figures (NaN / 0 when the file does not give them).
    double calibrationUncertaintyMg = std::numeric_limits<double>::quiet_NaN();
    std::size_t distinctOrientations = 0;
    NormStatistics normBefore, normAfter;
};

/// The record of a calibration result: what it applies, and its figures.
/// Fitted on the recording's own still windows (not given from elsewhere).
bool fittedOnOwnData(const CoefficientRecord& record);

CoefficientRecord recordOf(const CalibrationResult& result, const std::string& recording,
                           double consideredHours);

/// Reads accelcal's JSON (the coefficients it applied) or a GGIR CSV (',' or, as GGIR's
/// sep_reports/dec_reports may write it, ';' with decimal commas). From a CSV with
/// several rows, the row whose filename is recordingName (GGIR's "meta_…RData" names
/// included); the only row when there is one. Temperature terms are applied as GGIR
/// applies them: around meantempcal, and not at all without that column (notes say so).
/// Throws Error naming the file.
CoefficientRecord readCoefficients(const std::string& path, const std::string& recordingName = {});

/// What an accelcal result (or a bare coefficient object) parsed from path says.
/// Throws Error naming path when it lacks the coefficients.
CoefficientRecord recordOfResultJson(const std::string& path, const nlohmann::json& result);

/// GGIR's backup.cal.coef columns, in order.
std::string ggirCsvHeader();
/// One row: the coefficients to apply, errors in g, the still windows, the hours
/// considered, whether temperature was used, the QC in one sentence.
std::string ggirCsvRow(const CoefficientRecord& record);

/// Why GGIR, which reads the CSV with data.table::fread and matches a row by its exact
/// filename, could not give a row of this file name to its recording ("" when it can).
std::string ggirUnmatchableName(const std::string& name);

}  // namespace accelcal
