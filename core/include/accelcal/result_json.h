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
/// gaps, applied (the coefficients to apply), intercept_form, options.
std::string resultToJson(const FileCalibration& calibration);

/// The truth of a simulated recording: options, miscalibration in both forms, summary.
std::string simulationTruthToJson(const SimulationOptions& options,
                                  const SimulationSummary& summary);

}  // namespace accelcal
