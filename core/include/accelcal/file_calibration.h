// SPDX-License-Identifier: GPL-3.0-or-later
// What a recording's calibration is made with and what it gave: the options of every
// step and the result with its windows. Types only, so that what writes, reads or decides
// on a calibration (result_json.h, still_point_tables.h, calibration_state.h,
// option_table.h) needs these and not the pipeline that makes them (pipeline.h).
#pragma once

#include <string>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/features.h"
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

}  // namespace accelcal
