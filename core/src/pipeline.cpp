// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/pipeline.h"

#include "accelcal/calibration_state.h"
#include "accelcal/coefficient_choice.h"
#include "accelcal/option_table.h"
#include "accelcal/still_point_tables.h"

namespace accelcal {

FileCalibration calibrateFeatures(RecordingInfo info, FeatureSet features,
                                  const PipelineOptions& options, const Progress& progress) {
    validate(options);
    CalibrationState state(options);
    state.setRecording(std::move(info), std::make_shared<const FeatureSet>(std::move(features)));
    if (!options.coefficientsFile.empty()) {
        const CoefficientTarget target{state.info().path, state.info().serial,
                                       state.features().timeline.firstS,
                                       state.features().timeline.lastS};
        state.setGiven(givenCoefficientsFor(options.coefficientsFile, target, options.anyDevice));
    } else if (!options.poolTables.empty()) {
        std::vector<StillPointTable> tables;
        for (const std::string& path : options.poolTables)
            tables.push_back(readStillPointTable(path));
        std::vector<Finding> notes;
        const StillPoints pooled =
            poolStillPoints(state.points(), state.info().serial, tables, options.anyDevice, notes);
        CalibrationResult fit = calibrate(pooled, options.calibration, progress);
        fit.findings.insert(fit.findings.end(), notes.begin(), notes.end());
        state.setFit(std::move(fit));
    } else {
        state.setFit(state.fitJob()(progress));
    }
    return state.snapshot();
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
