// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/pipeline.h"

#include "accelcal/calibration_state.h"
#include "accelcal/coefficient_choice.h"
#include "accelcal/option_table.h"

namespace accelcal {

FileCalibration calibrateFeatures(RecordingInfo info, FeatureSet features,
                                  const PipelineOptions& options, const Progress& progress) {
    validate(options);
    const auto featureSet = std::make_shared<FeatureSet>(std::move(features));
    CalibrationState state(options);
    state.setRecording(std::move(info), featureSet);
    if (!options.coefficientsFile.empty()) {
        const CoefficientTarget target{state.info().path, state.info().serial,
                                       state.features().timeline.firstS,
                                       state.features().timeline.lastS};
        state.setGiven(givenCoefficientsFor(options.coefficientsFile, target, options.anyDevice));
    } else {
        state.setFit(state.fitJob()(progress));  // pooled with options.poolTables, if any
    }
    FileCalibration f = state.snapshotWithoutFeatures();
    f.features = std::move(*featureSet);  // the state's last use: the windows move, not copy
    return f;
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
