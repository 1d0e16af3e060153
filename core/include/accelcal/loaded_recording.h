// SPDX-License-Identifier: GPL-3.0-or-later
// A recording read once into memory with its features and overview: what the desktop
// application works on. Reading fills the store, the window features and the overview
// in one pass over the file.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "accelcal/features.h"
#include "accelcal/input_identity.h"
#include "accelcal/load_preview.h"
#include "accelcal/overview.h"
#include "accelcal/progress.h"
#include "accelcal/readers.h"
#include "accelcal/sample_store.h"

namespace accelcal {

struct LoadedRecording {
    RecordingInfo info;
    std::optional<InputIdentity>
        identity;  // the file as it was when read (a saved result names it)
    SampleStore store;
    MinMaxPyramid overview;
    FeatureSet features;

    std::size_t bytes() const {
        return store.bytes() + overview.bytes() + features.windows.capacity() * sizeof(Window);
    }
};

/// Reads path into memory. Throws Error (file problems) or Cancelled. A recording that
/// would need more than memoryBudgetBytes (0: nine tenths of availableMemoryBytes()) is
/// refused with an Error that says so and points to the command line, which streams:
/// before reading when its size tells, or as soon as the samples read pass the budget.
/// A preview, when given, is kept up to date with what has been read, for a window to
/// draw while the rest is read.
std::shared_ptr<LoadedRecording> loadRecording(const std::string& path, const ReadOptions& read,
                                               const FeatureOptions& features,
                                               const Progress& progress = {},
                                               std::uint64_t memoryBudgetBytes = 0,
                                               LoadPreview* preview = nullptr);

/// What holding n samples takes at most, with the overview and the features (bytes): the
/// values as float32, as those that fit no 16-bit coding are held (sample_column.h).
std::uint64_t bytesToHold(std::uint64_t samples, bool withTemperature);

/// Window features of a loaded recording with other options (from memory, no file).
FeatureSet recomputeFeatures(const LoadedRecording& recording, const FeatureOptions& options,
                             const Progress& progress = {});

}  // namespace accelcal
