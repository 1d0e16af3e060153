// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_store.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace accelcal {

// A sample joins the current run when it lies within half the tolerance of the run's
// line; the line then pivots on the run's first sample to pass through it, which moves
// the line by at most half the tolerance at any earlier sample.
void TimeAxis::append(const double* t, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++count_) {
        if (!runs_.empty()) {
            Run& r = runs_.back();
            const double k = static_cast<double>(count_ - r.first);
            if (r.periodS > 0) {
                if (std::fabs(t[i] - (r.startS + k * r.periodS)) <= 0.5 * toleranceS_) {
                    r.periodS = (t[i] - r.startS) / k;
                    continue;
                }
            } else if (t[i] > r.startS && count_ - r.first == 1 && t[i] - r.startS < 3600) {
                r.periodS = t[i] - r.startS;
                continue;
            }
        }
        runs_.push_back({count_, t[i], 0});
    }
}

double TimeAxis::at(std::size_t i) const {
    auto it = std::upper_bound(runs_.begin(), runs_.end(), static_cast<std::uint64_t>(i),
                               [](std::uint64_t v, const Run& r) { return v < r.first; });
    const Run& r = *(it - 1);
    return r.startS + static_cast<double>(i - r.first) * r.periodS;
}

void TimeAxis::fill(std::size_t from, std::size_t n, double* out) const {
    if (n == 0) return;
    auto it = std::upper_bound(runs_.begin(), runs_.end(), static_cast<std::uint64_t>(from),
                               [](std::uint64_t v, const Run& r) { return v < r.first; }) -
              1;
    for (std::size_t i = from; i < from + n; ++i) {
        while (it + 1 != runs_.end() && (it + 1)->first <= i)
            ++it;
        out[i - from] = it->startS + static_cast<double>(i - it->first) * it->periodS;
    }
}

double timeToleranceFor(const RecordingInfo& info) {
    double t = std::pow(10.0, -std::clamp(info.timeDecimals, 0, 6));
    if (info.nominalRateHz > 0) t = std::min(t, 0.25 / info.nominalRateHz);
    return std::max(t, 1e-6);
}

std::size_t TimeAxis::lowerBound(double t) const {
    if (runs_.empty()) return 0;
    auto it = std::upper_bound(runs_.begin(), runs_.end(), t,
                               [](double v, const Run& r) { return v < r.startS; });
    if (it == runs_.begin()) return 0;
    const Run& r = *(it - 1);
    const std::uint64_t end = it == runs_.end() ? count_ : it->first;
    std::uint64_t i = r.first;
    if (r.periodS > 0) {
        const double k = std::ceil((t - r.startS) / r.periodS);
        i = r.first + static_cast<std::uint64_t>(
                          std::max(0.0, std::min(k, static_cast<double>(end - r.first))));
    }
    // Settle rounding: the first index at or after t.
    while (i > r.first && at(static_cast<std::size_t>(i - 1)) >= t)
        --i;
    while (i < end && at(static_cast<std::size_t>(i)) < t)
        ++i;
    return static_cast<std::size_t>(i);
}

void SampleStore::append(const SampleChunk& c) {
    for (const SampleChunk::ClockRun& run : c.clockRuns)  // kept where they change, by sample index
        if (clockRuns_.empty() || clockRuns_.back().writeOffsetS != run.writeOffsetS)
            clockRuns_.push_back({x_.size() + run.first, run.writeOffsetS});
    time_.append(c.timeS.data(), c.size());
    x_.append(c.x.data(), c.size());
    y_.append(c.y.data(), c.size());
    z_.append(c.z.data(), c.size());
    temperature_.append(c.temperatureC.data(), c.temperatureC.size());
}

void SampleStore::reserve(std::size_t n, bool withTemperature) {
    x_.reserve(n);
    y_.reserve(n);
    z_.reserve(n);
    if (withTemperature) temperature_.reserve(n);
}

void SampleStore::declare(const std::array<CountCoding, 3>& coding) {
    x_.declare(coding[0]);
    y_.declare(coding[1]);
    z_.declare(coding[2]);
}

std::size_t SampleStore::bytes() const {
    return x_.bytes() + y_.bytes() + z_.bytes() + temperature_.bytes() + time_.bytes();
}

namespace {

class StoreReader final : public SampleReader {
public:
    StoreReader(const SampleStore& store, RecordingInfo info)
        : store_(store), info_(std::move(info)) {}
    const RecordingInfo& info() const override { return info_; }
    double fractionRead() const override {
        return store_.size() ? static_cast<double>(next_) / static_cast<double>(store_.size())
                             : 1.0;
    }
    bool read(SampleChunk& c) override {
        c.clear();
        const std::size_t n = std::min<std::size_t>(1 << 16, store_.size() - next_);
        if (n == 0) return false;
        c.reserve(n, store_.hasTemperature());
        c.timeS.resize(n);
        store_.time().fill(next_, n, c.timeS.data());
        c.x.resize(n);
        c.y.resize(n);
        c.z.resize(n);
        store_.x().copy(next_, n, c.x.data());
        store_.y().copy(next_, n, c.y.data());
        store_.z().copy(next_, n, c.z.data());
        if (store_.hasTemperature())
            for (std::size_t i = next_; i < next_ + n; ++i)
                c.temperatureC.push_back(store_.temperatureC(i));
        // The clock runs of these samples, as the file's reader gave them.
        const auto& runs = store_.clockRuns();
        auto it = std::upper_bound(
            runs.begin(), runs.end(), next_,
            [](std::size_t i, const SampleChunk::ClockRun& r) { return i < r.first; });
        if (it != runs.begin()) c.clockRuns.push_back({0, std::prev(it)->writeOffsetS});
        for (; it != runs.end() && it->first < next_ + n; ++it)
            c.clockRuns.push_back({it->first - next_, it->writeOffsetS});
        next_ += n;
        return true;
    }

private:
    const SampleStore& store_;
    RecordingInfo info_;
    std::size_t next_ = 0;
};

}  // namespace

std::unique_ptr<SampleReader> SampleStore::reader(const RecordingInfo& info) const {
    return std::make_unique<StoreReader>(*this, info);
}

}  // namespace accelcal
