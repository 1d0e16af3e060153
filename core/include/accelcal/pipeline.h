// SPDX-License-Identifier: GPL-3.0-or-later
// One recording from file to calibration result: read -> window features -> still
// selection -> gates -> fit -> QC. The CLI calls calibrateFile per file; the GUI runs
// the same steps one by one so it can show each.
#pragma once

#include <string>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/features.h"
#include "accelcal/progress.h"
#include "accelcal/readers.h"
#include "accelcal/stillness.h"

namespace accelcal {

struct PipelineOptions {
    ReadOptions read;
    FeatureOptions features;
    StillnessOptions stillness;
    CalibrationOptions calibration;
    /// When set: apply this file's coefficients (accelcal JSON, or a GGIR CSV's row for
    /// the recording), or those of a folder's result of the same device nearest in time
    /// (coefficient_choice.h), instead of fitting; the still windows only judge them.
    std::string coefficientsFile;
    /// Still-point tables of other recordings of this device (still_point_tables.h): the
    /// fit takes their used windows together with this recording's (not with
    /// coefficientsFile).
    std::vector<std::string> poolTables;
    /// Apply given coefficients, or pool still windows, of another device serial too
    /// (refused otherwise).
    bool anyDevice = false;
};

struct FileCalibration {
    RecordingInfo info;
    FeatureSet features;
    StillSelection still;
    PipelineOptions options;
    CalibrationResult result;
};

/// Fits on features already extracted (re-run when the threshold or method changes), or
/// judges the given coefficients. Throws Error when the coefficient file cannot be used.
FileCalibration calibrateFeatures(RecordingInfo info, FeatureSet features,
                                  const PipelineOptions& options, const Progress& progress = {});

FileCalibration calibrateReader(SampleReader& reader, const PipelineOptions& options,
                                const Progress& progress = {});

/// Throws Error when the file cannot be read; a refused calibration is a result.
FileCalibration calibrateFile(const std::string& path, const PipelineOptions& options,
                              const Progress& progress = {});

}  // namespace accelcal
