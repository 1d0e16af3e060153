#include "accelcal/loaded_recording.h"

#include <algorithm>

#include "accelcal/error.h"

namespace accelcal {
std::shared_ptr<LoadedRecording> loadRecording(const std::string& path, const ReadOptions& read,
                                               const FeatureOptions& featureOptions, const Progress& progress) {
    std::unique_ptr<SampleReader> reader = openRecording(path, read);
    auto loaded = std::make_shared<LoadedRecording>();
    loaded->store = SampleStore(timeToleranceFor(reader->info()));
    if (const std::uint64_t n = reader->estimatedSamples())
        loaded->store.reserve(static_cast<std::size_t>(n + n / 50 + 4096), reader->info().hasTemperature);
    try {
        FeatureExtractor extractor(featureOptions, reader->info().nominalRateHz, reader->info().hasTemperature);
        SampleChunk chunk;
        progress.update(0, "reading");
        while (reader->read(chunk)) {
            // The features see the times as stored, so that features recomputed from
            // memory later (another window length) agree with these exactly.
            const std::size_t first = loaded->store.size();
            loaded->store.append(chunk);
            loaded->store.time().fill(first, chunk.size(), chunk.timeS.data());
            extractor.add(chunk);
            progress.checkCancel();
            progress.update(reader->fractionRead(), "reading");
        }
        loaded->features = extractor.finish();
    } catch (const Error& e) {
        if (!e.file().empty()) throw;
        throw Error(path, e.where(), e.problem(), e.hint());
    }
    loaded->info = reader->info();
    if (loaded->store.size() == 0) throw Error(path, "", "the recording holds no samples");
    progress.update(1, "building the overview");
    loaded->overview.build(loaded->store);
    return loaded;
}

FeatureSet recomputeFeatures(const LoadedRecording& r, const FeatureOptions& options, const Progress& progress) {
    std::unique_ptr<SampleReader> reader = r.store.reader(r.info);
    return extractFeatures(*reader, options, progress);
}

}  // namespace accelcal
