// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/loaded_recording.h"

#include <algorithm>
#include <new>

#include "accelcal/error.h"
#include "accelcal/memory_budget.h"

namespace accelcal {
namespace {

[[noreturn]] void tooLargeToShow(const std::string& path, std::uint64_t samples,
                                 std::uint64_t needBytes, std::uint64_t budgetBytes) {
    throw Error(
        path, "",
        "too large to show: its " + std::to_string((samples + 500000) / 1000000) +
            " million samples need about " + formatBytes(needBytes) + " of memory, and about " +
            formatBytes(budgetBytes) + " can be taken",
        "accelcal-cli calibrate reads it as a stream in a few tens of MB; or close other programs "
        "and open it again");
}

}  // namespace

std::uint64_t bytesToHold(std::uint64_t samples, bool withTemperature) {
    const std::uint64_t perSample =
        3 * sizeof(float) + (withTemperature ? sizeof(std::int16_t) : 0);
    return samples * perSample + samples * perSample / 10;  // + the overview, the features
}

std::shared_ptr<LoadedRecording> loadRecording(const std::string& path, const ReadOptions& read,
                                               const FeatureOptions& featureOptions,
                                               const Progress& progress, std::uint64_t budgetBytes,
                                               LoadPreview* preview) {
    if (budgetBytes == 0) {
        const std::uint64_t available = availableMemoryBytes();
        budgetBytes = available == UINT64_MAX ? UINT64_MAX : available / 10 * 9;
    }
    std::unique_ptr<SampleReader> reader = openRecording(path, read);
    const bool temperature = reader->info().hasTemperature;
    auto loaded = std::make_shared<LoadedRecording>();
    loaded->store = SampleStore(timeToleranceFor(reader->info()));
    if (reader->info().countCoding) loaded->store.declare(*reader->info().countCoding);
    loaded->identity = identifyInput(path);
    if (const std::uint64_t n = reader->estimatedSamples()) {
        if (bytesToHold(n, temperature) > budgetBytes)
            tooLargeToShow(path, n, bytesToHold(n, temperature), budgetBytes);
        loaded->store.reserve(static_cast<std::size_t>(n + n / 50 + 4096), temperature);
    }
    // Refusing part way: the whole recording's size, from how far the reader got.
    auto refuse = [&](std::uint64_t samplesSoFar) {
        const double fraction = reader->fractionRead();
        const auto whole =
            fraction > 0.01 ? static_cast<std::uint64_t>(samplesSoFar / fraction) : samplesSoFar;
        tooLargeToShow(path, whole, bytesToHold(whole, temperature), budgetBytes);
    };
    try {
        FeatureExtractor extractor(featureOptions, reader->info().nominalRateHz,
                                   reader->info().hasTemperature);
        extractor.reserveFor(reader->estimatedSamples());
        if (preview) preview->begin(reader->estimatedSamples(), reader->info().nominalRateHz);
        SampleChunk chunk;
        progress.update(0, "reading");
        while (reader->read(chunk)) {
            // The features see the times as stored, so that features recomputed from
            // memory later (another window length) agree with these exactly.
            const std::size_t first = loaded->store.size();
            // A size the reader could not tell beforehand (gzip) is checked as it grows.
            if (bytesToHold(first + chunk.size(), temperature) > budgetBytes)
                refuse(first + chunk.size());
            loaded->store.append(chunk);
            loaded->store.time().fill(first, chunk.size(), chunk.timeS.data());
            extractor.add(chunk);
            if (preview) preview->add(chunk, reader->fractionRead());
            progress.checkCancel();
            progress.update(reader->fractionRead(), "reading");
        }
        loaded->features = extractor.finish();
        if (preview) preview->finish();
    } catch (const Error& e) {
        if (!e.file().empty()) throw;
        throw Error(path, e.where(), e.problem(), e.hint());
    } catch (const std::bad_alloc&) {
        // Not the budget's refusal: the system would give no more, whatever the estimate
        // said (comparing the two figures would read as a contradiction).
        const std::uint64_t held = loaded->store.size();
        loaded.reset();  // give the memory back before saying so
        throw Error(path, "",
                    "too large to show: the system gave no more memory after " +
                        std::to_string((held + 500000) / 1000000) + " million samples",
                    "accelcal-cli calibrate reads it as a stream in a few tens of MB; or close "
                    "other programs "
                    "and open it again");
    }
    loaded->info = reader->info();
    if (loaded->store.size() == 0) throw Error(path, "", "the recording holds no samples");
    progress.update(1, "building the overview");
    loaded->overview.build(loaded->store);
    return loaded;
}

FeatureSet recomputeFeatures(const LoadedRecording& r, const FeatureOptions& options,
                             const Progress& progress) {
    std::unique_ptr<SampleReader> reader = r.store.reader(r.info);
    return extractFeatures(*reader, options, progress);
}

}  // namespace accelcal
