// SPDX-License-Identifier: GPL-3.0-or-later
// Reading ahead: a reader's next chunks are decoded on a thread of their own while the
// caller works on the last one (the window features, the sample store, the corrected
// export), so that decoding and the work after it share the two cores. The chunks are
// the inner reader's own, in its order, so every result is the same as without it.
// It pays where decoding costs about what the caller's work does (.cwa: 0.74x the time
// of one thread); where decoding costs several times more (.gt3x, .bin) the samples
// crossing between cores cost more than the overlap saves (measured 0.9x or slower), and
// CSV parses its blocks in pieces on several threads instead (csv_reader.cpp).
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "accelcal/recording.h"

namespace accelcal::readers {

class ReadAheadReader final : public SampleReader {
public:
    explicit ReadAheadReader(std::unique_ptr<SampleReader> inner);
    /// Reads ahead of a reader the caller keeps (and keeps alive while this one lives).
    explicit ReadAheadReader(SampleReader& inner);
    ~ReadAheadReader() override;
    ReadAheadReader(const ReadAheadReader&) = delete;
    ReadAheadReader& operator=(const ReadAheadReader&) = delete;

    /// The inner reader's description as it stood after the chunk last handed out.
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return fractionRead_; }
    std::uint64_t estimatedSamples() const override { return estimatedSamples_; }

private:
    // One inner read() and what it left: its chunk, or its error, with the description
    // and the progress as they were right after it.
    struct Step {
        SampleChunk chunk;
        bool more = false;
        std::exception_ptr error;
        RecordingInfo info;
        double fractionRead = 0;
    };
    void produce();

    // Chunks decoded ahead at most: enough to keep the decoder busy while the caller
    // works, few enough to cost a few MB (a chunk is at most a few hundred thousand samples).
    static constexpr std::size_t kStepsAhead = 2;

    std::unique_ptr<SampleReader> owned_;
    SampleReader* inner_;  // touched by the decoding thread only, once it runs
    RecordingInfo info_;
    double fractionRead_ = 0;
    std::uint64_t estimatedSamples_ = 0;
    bool finished_ = false;

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Step> ready_;          // decoded, in order
    std::vector<SampleChunk> spare_;  // handed back, for their buffers
    bool stop_ = false;
    std::thread decoder_;  // started at the first read(), so opening stays on the caller's thread
};

}  // namespace accelcal::readers
