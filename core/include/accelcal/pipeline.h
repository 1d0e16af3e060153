// SPDX-License-Identifier: GPL-3.0-or-later
// One recording from file to calibration result: read -> window features -> still
// selection -> gates -> fit -> QC. The CLI calls calibrateFile per file; the GUI runs
// the same steps one by one so it can show each.
#pragma once

#include <string>
#include <vector>

#include "accelcal/file_calibration.h"
#include "accelcal/progress.h"
#include "accelcal/readers.h"

namespace accelcal {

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
