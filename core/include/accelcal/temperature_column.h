// SPDX-License-Identifier: GPL-3.0-or-later
// A recording's temperature held in memory: the nearest hundredth of a degree per sample
// (int16), in pages of 4,096 samples, each kept as its runs of one value where that is
// smaller. Devices read their thermometer once a block (.cwa: every 80 to 120 samples;
// GENEActiv: every 300) and it moves slowly: a real AX3 changes reading about once in 500
// samples, so a page is a few runs of 4 bytes instead of 8 KB. A page that varies more
// keeps every value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace accelcal {

class TemperatureColumn {
public:
    static constexpr std::size_t kPageSamples = 4096;
    /// What a temperature is held as: hundredths of a degree, rounded, within int16.
    static std::int16_t centiC(float temperatureC);

    void append(const float* temperaturesC, std::size_t n);
    /// Room for the pages of about n samples.
    void reserve(std::size_t n);

    std::size_t size() const { return pages_.size() * kPageSamples + pending_.size(); }
    bool empty() const { return size() == 0; }
    float operator[](std::size_t i) const { return centiAt(i) * 0.01f; }

    std::size_t bytes() const;  // of the values held
    /// Of the complete pages, the fraction kept as runs.
    double runFraction() const;

private:
    struct Run {
        std::uint16_t first;  // its first sample, within the page
        std::int16_t centiC;
    };
    struct Page {
        std::size_t at;      // its first run in runs_, or its first value in values_
        std::uint32_t runs;  // 0: the page is kept as every value
    };
    // A page of more runs than this is smaller as its values.
    static constexpr std::size_t kMostRuns = kPageSamples * sizeof(std::int16_t) / sizeof(Run) / 2;

    std::int16_t centiAt(std::size_t i) const;
    void sealPage();  // pending_ becomes a page

    std::vector<Page> pages_;
    std::vector<Run> runs_;
    std::vector<std::int16_t> values_;   // of the pages kept as every value
    std::vector<std::int16_t> pending_;  // the last page, until it is complete
};

}  // namespace accelcal
