// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON result of a calibration: a stable interface that other tools read. The keys
// listed in resultToJson's comment never change meaning; new keys may be added.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "accelcal/file_calibration.h"
#include "accelcal/input_identity.h"
#include "accelcal/simulate.h"

namespace accelcal {

/// Keys: file, format, samples, sample_rate_hz, duration_h, window_s, threshold_mg,
/// windows, still_windows, sphere (per axis min_g/max_g, criterion_g, populated),
/// method, offset_g[3], scale[3], temperature_coefficient_g_per_c[3],
/// reference_temperature_c (null without temperature), standard_error (the same three
/// keys, or null), error_before_mg, error_after_mg, iterations, accepted, qc
/// (sentences); and more: accelcal_version, device, serial, start_time, time_zone,
/// gaps, applied (the coefficients to apply), intercept_form, options, coefficients_from
/// (null for a fit; method is then "given"), considered_hours, input (the recording's
/// identity, or null), metadata (without personal fields unless kept); review (only in a
/// result a person changed: study.h).
struct ResultWriteOptions {
    bool keepPersonalMetadata = false;   // personal_metadata.h: left out by default
    std::optional<InputIdentity> input;  // the recording as it was read
};
std::string resultToJson(const FileCalibration& calibration, const ResultWriteOptions& write = {});

/// A result's file name ends so: <file name>.<tag>.calibration.json (the CLI's outputs).
inline constexpr const char* kResultSuffix = ".calibration.json";
/// The result files in folder (not its subfolders), sorted by name.
std::vector<std::string> resultFilesIn(const std::string& folder);

/// The options a result was made with, as the "options" object of its JSON.
std::string optionsToJson(const PipelineOptions& options);
/// The options of a result's "options" object, so that a recording can be opened again
/// as it was calibrated; keys a result lacks (an older version's) keep their defaults.
/// Throws Error (where: "options") for a value of the wrong kind or out of its range.
PipelineOptions optionsFromJson(const nlohmann::json& options);
/// True when resultPath is an accelcal result of this very recording (the same stored
/// identity: path, size, modification time, first and last blocks) made with these
/// options and the same choice of personal metadata, so a batch can skip it; false when
/// it is missing, unreadable, older than identities, or of another recording or options.
bool resultUpToDate(const std::string& resultPath, const InputIdentity& input,
                    const PipelineOptions& options, const ResultWriteOptions& write);
/// The identity stored in a result; nullopt when it has none or cannot be read.
std::optional<InputIdentity> storedIdentity(const std::string& resultPath);

/// The truth of a simulated recording: options, miscalibration in both forms, summary.
std::string simulationTruthToJson(const SimulationOptions& options,
                                  const SimulationSummary& summary);

}  // namespace accelcal
