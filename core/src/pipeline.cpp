// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/pipeline.h"

#include "accelcal/coefficient_choice.h"
#include "accelcal/option_table.h"
#include "accelcal/still_point_tables.h"

namespace accelcal {

FileCalibration calibrateFeatures(RecordingInfo info, FeatureSet features,
                                  const PipelineOptions& options, const Progress& progress) {
    validate(options);
    FileCalibration out;
    out.info = std::move(info);
    out.features = std::move(features);
    out.options = options;
    out.still = selectStill(out.features, options.stillness);
    const StillPoints points = gatherStillPoints(out.features, out.still);
    if (options.coefficientsFile.empty() && options.poolTables.empty()) {
        out.result = calibrate(points, options.calibration, progress);
    } else if (options.coefficientsFile.empty()) {
        std::vector<StillPointTable> tables;
        for (const std::string& path : options.poolTables) tables.push_back(readStillPointTable(path));
        std::vector<Finding> notes;
        const StillPoints pooled = poolStillPoints(points, out.info.serial, tables, options.anyDevice, notes);
        out.result = calibrate(pooled, options.calibration, progress);
        out.result.findings.insert(out.result.findings.end(), notes.begin(), notes.end());
    } else {
        const CoefficientTarget target{out.info.path, out.info.serial, out.features.timeline.firstS,
                                       out.features.timeline.lastS};
        out.result = evaluateGivenCoefficients(points, givenCoefficientsFor(options.coefficientsFile, target, options.anyDevice),
                                               out.info.hasTemperature, options.calibration);
    }
    return out;
}

FileCalibration calibrateReader(SampleReader& reader, const PipelineOptions& options,
                                const Progress& progress) {
    validate(options);  // before the long read, not after it
    FeatureSet features = extractFeatures(reader, options.features, progress);
    progress.update(1, "fitting");
    return calibrateFeatures(reader.info(), std::move(features), options, progress);
}

FileCalibration calibrateFile(const std::string& path, const PipelineOptions& options,
                              const Progress& progress) {
    std::unique_ptr<SampleReader> reader = openRecording(path, options.read);
    return calibrateReader(*reader, options, progress);
}

}  // namespace accelcal
