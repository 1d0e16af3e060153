// SPDX-License-Identifier: GPL-3.0-or-later
// A min/max pyramid over a stored recording, so that a plot of a week at 100 Hz shows
// every spike at any zoom while handing the chart only about two points per pixel
// column (docs/building.md: never give Qt Charts raw samples). Level k holds, per bucket of
// 64 * 4^k samples, the minimum and maximum of x, y, z and the vector magnitude.
#pragma once

#include <array>
#include <vector>

#include "accelcal/sample_store.h"

namespace accelcal {

enum Channel { kX = 0, kY = 1, kZ = 2, kMagnitude = 3 };

struct Envelope {
    bool raw = false;           // true: the samples themselves (lo == hi)
    std::vector<double> timeS;  // one time per column (or per sample)
    std::array<std::vector<float>, 4> lo, hi;
};

class MinMaxPyramid {
public:
    static constexpr std::size_t kBaseBucket = 64;
    void build(const SampleStore& store);
    /// The envelope of [t0, t1) in about `columns` columns; the raw samples (with one
    /// neighbour each side) when there are fewer than 2 * columns of them.
    Envelope query(const SampleStore& store, double t0S, double t1S, int columns) const;
    std::size_t bytes() const;
    std::size_t levels() const { return levels_.size(); }

private:
    struct Level {
        std::size_t bucket = 0;  // samples per bucket
        std::array<std::vector<float>, 4> lo, hi;
    };
    std::vector<Level> levels_;
};

}  // namespace accelcal
