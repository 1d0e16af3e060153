// SPDX-License-Identifier: GPL-3.0-or-later
#include <string>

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

}  // namespace accelcal
