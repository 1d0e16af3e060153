// SPDX-License-Identifier: GPL-3.0-or-later
// A realistic synthetic recording with a known truth: days of wear with sleep, sitting,
// walking and non-wear, still periods in many orientations, sensor noise, a daily
// temperature cycle, and a chosen miscalibration. Deterministic by seed: the same
// seed gives the same schedule whatever the rate. It makes the bundled sample, the
// test data and the benchmark data.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "accelcal/coefficients.h"
#include "accelcal/progress.h"
#include "accelcal/recording.h"

namespace accelcal {

/// The default miscalibration: offsets of tens of mg, gains off by 1-3 %, temperature
/// slopes of about 1 mg/°C around 25 °C: typical of devices in the field.
Coefficients defaultMiscalibration();

struct SimulationOptions {
    double days = 3;
    double rateHz = 30;
    std::uint64_t seed = 1;
    double startS = 1767571200;  // 2026-01-05 00:00:00, a Monday
    /// The calibration that undoes the simulated sensor's error: applying it to the raw
    /// samples gives the true acceleration.
    Coefficients truth = defaultMiscalibration();
    double noiseSdG = 0.004;  // white sensor noise per axis
    bool temperature = true;  // write a temperature channel (the sensor drifts either way)
    double nonWearHoursPerDay = 1.5;
};

/// Counts of what the schedule held, for the truth file.
struct SimulationSummary {
    std::uint64_t samples = 0;
    int stillSegments = 0;    // rests and sleep postures, each in its own orientation
    int movingSegments = 0;   // walking, fidgeting, light activity, posture changes
    int nonWearSegments = 0;  // device off the wrist, lying on a table
    double minTemperatureC = 0, maxTemperatureC = 0;
};

/// The simulated recording as a sample source (no file involved).
class SimulatedRecording : public SampleReader {
public:
    explicit SimulatedRecording(const SimulationOptions& options, std::size_t chunkSamples = 65536);
    ~SimulatedRecording() override;
    const RecordingInfo& info() const override;
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override;
    std::uint64_t estimatedSamples() const override;
    const SimulationSummary& summary() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

/// Writes the recording as CSV (time,x,y,z[,temperature]; gzip when the name ends in
/// .gz) to a temporary name, renamed when complete. Returns what the schedule held.
SimulationSummary writeSimulatedCsv(const SimulationOptions& options, const std::string& path,
                                    const Progress& progress = {});

/// What a name asks a simulated recording to be written as: .csv or .csv.gz (CSV),
/// .cwa (Axivity AX3 packed, 1/256 g, cwa_writer.h), in any case; anything else: None.
enum class SimulatedForm { None, Csv, Cwa };
SimulatedForm simulatedFormFor(std::string_view path);

/// Writes the recording in the form its name asks for. Throws Error naming path for
/// another name (never CSV bytes under a device format's name), or for a .cwa at a rate
/// the format cannot hold (6.25 · 2^k Hz).
SimulationSummary writeSimulated(const SimulationOptions& options, const std::string& path,
                                 const Progress& progress = {});

}  // namespace accelcal
