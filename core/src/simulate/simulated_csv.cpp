#include <string>

#include "../text/number_format.h"
#include "accelcal/output_file.h"
#include "accelcal/simulate.h"

namespace accelcal {

SimulationSummary writeSimulatedCsv(const SimulationOptions& options, const std::string& path,
                                    const Progress& progress) {
    SimulatedRecording recording(options);
    const RecordingInfo& info = recording.info();
    OutputFile out(path, OutputFile::wantsGzip(path));
    std::string text = options.temperature ? "time,x,y,z,temperature\n" : "time,x,y,z\n";
    SampleChunk chunk;
    // 4 decimals: 0.1 mg, far below the sensor noise; temperature to 0.01 °C.
    constexpr int kValueDecimals = 4;
    while (recording.read(chunk)) {
        text.reserve(chunk.size() * 48);
        for (std::size_t i = 0; i < chunk.size(); ++i) {
            text::appendFixed(text, chunk.timeS[i], info.timeDecimals);
            text += ',';
            text::appendFixed(text, chunk.x[i], kValueDecimals);
            text += ',';
            text::appendFixed(text, chunk.y[i], kValueDecimals);
            text += ',';
            text::appendFixed(text, chunk.z[i], kValueDecimals);
            if (options.temperature) {
                text += ',';
                text::appendFixed(text, chunk.temperatureC[i], 2);
            }
            text += '\n';
        }
        out.write(text);
        text.clear();
        progress.checkCancel();
        progress.update(recording.fractionRead(), "simulating");
    }
    out.commit();
    return recording.summary();
}

}  // namespace accelcal
