// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/load_preview.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

void LoadPreview::begin(std::uint64_t expectedSamples, double rateHz) {
    std::lock_guard lock(mutex_);
    done_ = Snapshot();
    expectedSamples_ = expectedSamples;
    rateHz_ = rateHz;
    done_.bucketSamples = std::max<std::size_t>(
        kFewestSamples, static_cast<std::size_t>((expectedSamples + kBuckets - 1) / kBuckets));
    pendingSamples_ = 0;
}

void LoadPreview::closeBucket() {
    done_.timeS.push_back(pendingTimeS_);
    for (int a = 0; a < 3; ++a) {
        done_.lo[a].push_back(pendingLo_[a]);
        done_.hi[a].push_back(pendingHi_[a]);
    }
    pendingSamples_ = 0;
    // A recording longer than expected (or of unknown length): two buckets become one,
    // so there are never more than twice kBuckets.
    if (done_.timeS.size() == 2 * kBuckets) {
        for (std::size_t b = 0; b < kBuckets; ++b) {
            done_.timeS[b] = done_.timeS[2 * b];
            for (int a = 0; a < 3; ++a) {
                done_.lo[a][b] = std::min(done_.lo[a][2 * b], done_.lo[a][2 * b + 1]);
                done_.hi[a][b] = std::max(done_.hi[a][2 * b], done_.hi[a][2 * b + 1]);
            }
        }
        done_.timeS.resize(kBuckets);
        for (int a = 0; a < 3; ++a) {
            done_.lo[a].resize(kBuckets);
            done_.hi[a].resize(kBuckets);
        }
        done_.bucketSamples *= 2;
    }
}

void LoadPreview::add(const SampleChunk& chunk, double fractionRead) {
    if (chunk.empty()) return;
    std::lock_guard lock(mutex_);
    if (!std::isfinite(done_.firstS)) done_.firstS = chunk.timeS.front();
    const std::vector<float>* axis[3] = {&chunk.x, &chunk.y, &chunk.z};
    constexpr float kInf = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < chunk.size();) {
        if (pendingSamples_ == 0) {
            pendingTimeS_ = chunk.timeS[i];
            std::fill(pendingLo_, pendingLo_ + 3, kInf);
            std::fill(pendingHi_, pendingHi_ + 3, -kInf);
        }
        const std::size_t take = std::min(chunk.size() - i, done_.bucketSamples - pendingSamples_);
        for (int a = 0; a < 3; ++a) {
            const float* v = axis[a]->data() + i;
            float lo = pendingLo_[a], hi = pendingHi_[a];
            for (std::size_t k = 0; k < take; ++k) {  // (a NaN changes neither)
                lo = v[k] < lo ? v[k] : lo;
                hi = v[k] > hi ? v[k] : hi;
            }
            pendingLo_[a] = lo;
            pendingHi_[a] = hi;
        }
        pendingSamples_ += take;
        i += take;
        if (pendingSamples_ == done_.bucketSamples) closeBucket();
    }
    lastTimeS_ = chunk.timeS.back();
    double endS = lastTimeS_;
    if (expectedSamples_ > 0 && rateHz_ > 0)
        endS = done_.firstS + static_cast<double>(expectedSamples_) / rateHz_;
    else if (fractionRead > 0.01)
        endS = done_.firstS + (lastTimeS_ - done_.firstS) / fractionRead;
    done_.expectedEndS = std::max(endS, lastTimeS_);
}

void LoadPreview::finish() {
    std::lock_guard lock(mutex_);
    if (pendingSamples_ > 0) closeBucket();
    if (!done_.empty()) done_.expectedEndS = lastTimeS_;  // it ended here
}

bool LoadPreview::empty() const {
    std::lock_guard lock(mutex_);
    return done_.empty();
}

LoadPreview::Snapshot LoadPreview::snapshot() const {
    std::lock_guard lock(mutex_);
    return done_;
}

}  // namespace accelcal
