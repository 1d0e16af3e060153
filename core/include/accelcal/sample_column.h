// SPDX-License-Identifier: GPL-3.0-or-later
// One axis of a recording held in memory, in 2 bytes a sample where its values allow.
// Devices store counts of 10 to 16 bits times a scale (.cwa: 1/256 g; .gt3x: 1/1000 g
// once rounded as ActiLife does; GENEActiv: its calibration, which the reader declares),
// and text files a fixed number of decimals, so a page of samples whose values are all
// exactly one coding of 16-bit codes is kept as those codes; any other page as float32.
// Nothing is lost: a value read back is the float that was appended, bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "accelcal/recording.h"

namespace accelcal {

class SampleColumn {
public:
    static constexpr std::size_t kPageSamples = 4096;

    SampleColumn();
    /// The reader's own coding of the counts: tried first, before the steps.
    void declare(const CountCoding& coding);

    void append(const float* values, std::size_t n);
    /// Room for about n samples, so appending never copies; room never used is never
    /// touched, so it takes no memory.
    void reserve(std::size_t n);

    std::size_t size() const { return pages_.size() * kPageSamples + pending_.size(); }
    float operator[](std::size_t i) const;
    /// Values [from, from + n) into out.
    void copy(std::size_t from, std::size_t n, float* out) const;

    std::size_t bytes() const;  // of the values held
    /// Of the complete pages, the fraction kept as 16-bit codes.
    double packedFraction() const;

private:
    // perCount: 1 / value.countScale, to find a code.
    struct Coding {
        CountCoding value;
        double perCount;
    };
    struct Page {
        std::size_t at;  // its first value's index in codes_ or floats_
        int coding;      // its index in codings_; -1: the page is float32
    };
    void sealPage();  // pending_ becomes a page

    std::vector<Coding> codings_;  // tried in turn for each page: the declared one first
    std::vector<Page> pages_;
    std::vector<std::int16_t> codes_;
    std::vector<float> floats_;
    std::vector<float> pending_;  // the last page, until it is complete
    std::size_t lastCoding_ = 0;  // the last page's coding: tried first
};

}  // namespace accelcal
