// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/temperature_column.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

std::int16_t TemperatureColumn::centiC(float temperatureC) {
    return static_cast<std::int16_t>(
        std::clamp(std::lround(temperatureC * 100.0f), -32768L, 32767L));
}

void TemperatureColumn::reserve(std::size_t n) {
    pages_.reserve(n / kPageSamples + 1);
    pending_.reserve(kPageSamples);
}

void TemperatureColumn::append(const float* t, std::size_t n) {
    for (std::size_t i = 0; i < n;) {
        const std::size_t take = std::min(n - i, kPageSamples - pending_.size());
        for (std::size_t k = 0; k < take; ++k)
            pending_.push_back(centiC(t[i + k]));
        i += take;
        if (pending_.size() == kPageSamples) sealPage();
    }
}

void TemperatureColumn::sealPage() {
    std::size_t runs = 1;
    for (std::size_t k = 1; k < kPageSamples; ++k)
        runs += pending_[k] != pending_[k - 1];
    if (runs <= kMostRuns) {
        pages_.push_back({runs_.size(), static_cast<std::uint32_t>(runs)});
        runs_.push_back({0, pending_[0]});
        for (std::size_t k = 1; k < kPageSamples; ++k)
            if (pending_[k] != pending_[k - 1])
                runs_.push_back({static_cast<std::uint16_t>(k), pending_[k]});
    } else {
        pages_.push_back({values_.size(), 0});
        values_.insert(values_.end(), pending_.begin(), pending_.end());
    }
    pending_.clear();
}

std::int16_t TemperatureColumn::centiAt(std::size_t i) const {
    const std::size_t page = i / kPageSamples, within = i % kPageSamples;
    if (page == pages_.size()) return pending_[within];
    const Page& p = pages_[page];
    if (p.runs == 0) return values_[p.at + within];
    // The last run that starts at or before the sample.
    const auto first = runs_.begin() + static_cast<std::ptrdiff_t>(p.at);
    const auto after = std::upper_bound(first, first + p.runs, within,
                                        [](std::size_t k, const Run& r) { return k < r.first; });
    return std::prev(after)->centiC;
}

std::size_t TemperatureColumn::bytes() const {
    return pages_.capacity() * sizeof(Page) + runs_.capacity() * sizeof(Run) +
           (values_.capacity() + pending_.capacity()) * sizeof(std::int16_t);
}

double TemperatureColumn::runFraction() const {
    if (pages_.empty()) return 0;
    const auto asRuns =
        std::count_if(pages_.begin(), pages_.end(), [](const Page& p) { return p.runs > 0; });
    return static_cast<double>(asRuns) / static_cast<double>(pages_.size());
}

}  // namespace accelcal
