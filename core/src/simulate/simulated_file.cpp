// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cctype>
#include <string>

#include "accelcal/cwa_writer.h"
#include "accelcal/error.h"
#include "accelcal/sample_csv_writer.h"
#include "accelcal/simulate.h"

namespace accelcal {

SimulationSummary writeSimulatedCsv(const SimulationOptions& options, const std::string& path,
                                    const Progress& progress) {
    SimulatedRecording recording(options);
    // 4 decimals: 0.1 mg, far below the sensor noise; temperature to 0.01 °C.
    SampleCsvWriter writer(path, recording.info(), 4);
    SampleChunk chunk;
    while (recording.read(chunk)) {
        writer.write(chunk);
        progress.checkCancel();
        progress.update(recording.fractionRead(), "simulating");
    }
    writer.commit();
    return recording.summary();
}

SimulatedForm simulatedFormFor(std::string_view path) {
    std::string name(path);
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const auto endsWith = [&](std::string_view end) {
        return name.size() > end.size() && name.ends_with(end);
    };
    if (endsWith(".csv") || endsWith(".csv.gz")) return SimulatedForm::Csv;
    if (endsWith(".cwa")) return SimulatedForm::Cwa;
    return SimulatedForm::None;
}

SimulationSummary writeSimulated(const SimulationOptions& options, const std::string& path,
                                 const Progress& progress) {
    switch (simulatedFormFor(path)) {
        case SimulatedForm::Csv:
            return writeSimulatedCsv(options, path, progress);
        case SimulatedForm::Cwa: {
            // writeCwa refuses a rate the format cannot hold, before it creates a file.
            SimulatedRecording recording(options);
            writeCwa(recording, path, {}, progress);
            return recording.summary();
        }
        case SimulatedForm::None:
            break;
    }
    // Never a file whose name says one format and whose bytes are another.
    throw Error(path, "", "a simulated recording is written as .csv, .csv.gz or .cwa",
                "end the name in one of those");
}

}  // namespace accelcal
