// SPDX-License-Identifier: GPL-3.0-or-later
#include "read_ahead.h"

namespace accelcal::readers {

ReadAheadReader::ReadAheadReader(std::unique_ptr<SampleReader> inner) : ReadAheadReader(*inner) {
    owned_ = std::move(inner);
}

ReadAheadReader::ReadAheadReader(SampleReader& inner)
    : inner_(&inner),
      info_(inner.info()),
      fractionRead_(inner.fractionRead()),
      estimatedSamples_(inner.estimatedSamples()) {}

ReadAheadReader::~ReadAheadReader() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    if (decoder_.joinable()) decoder_.join();  // it finishes the chunk it is decoding
}

void ReadAheadReader::produce() {
    for (;;) {
        Step step;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return stop_ || ready_.size() < kStepsAhead; });
            if (stop_) return;
            if (!spare_.empty()) {
                step.chunk = std::move(spare_.back());
                spare_.pop_back();
            }
        }
        try {
            step.more = inner_->read(step.chunk);
            step.info = inner_->info();
            step.fractionRead = inner_->fractionRead();
        } catch (...) {  // handed to the caller in its place: nothing escapes this thread
            step.more = false;
            step.error = std::current_exception();
        }
        const bool last = !step.more;
        {
            std::lock_guard lock(mutex_);
            ready_.push_back(std::move(step));
        }
        changed_.notify_all();
        if (last) return;
    }
}

bool ReadAheadReader::read(SampleChunk& chunk) {
    if (finished_) {
        chunk.clear();
        return false;
    }
    if (!decoder_.joinable()) decoder_ = std::thread(&ReadAheadReader::produce, this);
    Step step;
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !ready_.empty(); });
        step = std::move(ready_.front());
        ready_.pop_front();
        spare_.push_back(std::move(chunk));
    }
    changed_.notify_all();
    finished_ = !step.more;
    if (step.error) {
        chunk.clear();  // info_ stays as it was after the last good chunk
        std::rethrow_exception(step.error);
    }
    info_ = std::move(step.info);
    fractionRead_ = step.fractionRead;
    chunk = std::move(step.chunk);
    return step.more;
}

}  // namespace accelcal::readers
