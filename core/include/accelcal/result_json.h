// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON result of a calibration: a stable interface that other tools read. The keys
// listed in resultToJson's comment never change meaning; new keys may be added.
#pragma once

#include <string>

#include "accelcal/pipeline.h"
#include "accelcal/simulate.h"

namespace accelcal {

/// Keys: file, format, samples, sample_rate_hz, duration_h, window_s, threshold_mg,
/// windows, still_windows, sphere (per axis min_g/max_g, criterion_g, populated),
/// method, offset_g[3], scale[3], temperature_coefficient_g_per_c[3],
/// reference_temperature_c (null without temperature), standard_error (the same three
/// keys, or null), error_before_mg, error_after_mg, iterations, accepted, qc
/// (sentences); and more: accelcal_version, device, serial, start_time, time_zone,
/// gaps, applied (the coefficients to apply), intercept_form, options, coefficients_from
/// (null for a fit; method is then "given"), considered_hours.
std::string resultToJson(const FileCalibration& calibration);

/// The options a result was made with, as the "options" object of its JSON.
std::string optionsToJson(const PipelineOptions& options);
/// True when resultPath is an accelcal result made with these options (so a batch can
/// skip its recording); false when it is missing, unreadable or made otherwise.
bool resultMadeWith(const std::string& resultPath, const PipelineOptions& options);

/// The truth of a simulated recording: options, miscalibration in both forms, summary.
std::string simulationTruthToJson(const SimulationOptions& options,
                                  const SimulationSummary& summary);

}  // namespace accelcal
