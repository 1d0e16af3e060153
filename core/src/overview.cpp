// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/overview.h"

#include <algorithm>
#include <cmath>

#include "accelcal/readers.h"
#include "run_in_pieces.h"

namespace accelcal {

void MinMaxPyramid::build(const SampleStore& s) {
    levels_.clear();
    const std::size_t n = s.size();
    if (n == 0) return;
    Level base;
    base.bucket = kBaseBucket;
    const std::size_t buckets = (n + kBaseBucket - 1) / kBaseBucket;
    for (int c = 0; c < 4; ++c) {
        base.lo[c].resize(buckets);
        base.hi[c].resize(buckets);
    }
    const SampleColumn* axis[3] = {&s.x(), &s.y(), &s.z()};
    // The base level in pieces at once: the load that came before kept one core busy.
    constexpr std::size_t kFewestBucketsAPiece = 16384;  // a thread for fewer costs more
    const std::size_t pieces = std::min<std::size_t>(static_cast<std::size_t>(readThreads(0)),
                                                     1 + buckets / kFewestBucketsAPiece);
    runInPieces(pieces, [&](std::size_t k) {
        float values[3][kBaseBucket];
        for (std::size_t b = buckets * k / pieces; b < buckets * (k + 1) / pieces; ++b) {
            const std::size_t from = b * kBaseBucket,
                              count = std::min(n, from + kBaseBucket) - from;
            for (int c = 0; c < 3; ++c) {
                axis[c]->copy(from, count, values[c]);
                const auto [lo, hi] = std::minmax_element(values[c], values[c] + count);
                base.lo[c][b] = *lo;
                base.hi[c][b] = *hi;
            }
            float mlo = 1e30f, mhi = -1e30f;
            for (std::size_t i = 0; i < count; ++i) {
                const float m =
                    std::sqrt(values[0][i] * values[0][i] + values[1][i] * values[1][i] +
                              values[2][i] * values[2][i]);
                mlo = std::min(mlo, m);
                mhi = std::max(mhi, m);
            }
            base.lo[kMagnitude][b] = mlo;
            base.hi[kMagnitude][b] = mhi;
        }
    });
    levels_.push_back(std::move(base));
    // Each level up merges four buckets of the one below, to a few hundred buckets.
    while (levels_.back().lo[0].size() > 512) {
        const Level& below = levels_.back();
        Level up;
        up.bucket = below.bucket * 4;
        const std::size_t m = (below.lo[0].size() + 3) / 4;
        for (int c = 0; c < 4; ++c) {
            up.lo[c].resize(m);
            up.hi[c].resize(m);
            for (std::size_t b = 0; b < m; ++b) {
                const std::size_t from = 4 * b, to = std::min(below.lo[c].size(), from + 4);
                up.lo[c][b] =
                    *std::min_element(below.lo[c].begin() + static_cast<std::ptrdiff_t>(from),
                                      below.lo[c].begin() + static_cast<std::ptrdiff_t>(to));
                up.hi[c][b] =
                    *std::max_element(below.hi[c].begin() + static_cast<std::ptrdiff_t>(from),
                                      below.hi[c].begin() + static_cast<std::ptrdiff_t>(to));
            }
        }
        levels_.push_back(std::move(up));
    }
}

std::size_t MinMaxPyramid::bytes() const {
    std::size_t b = 0;
    for (const Level& l : levels_)
        for (int c = 0; c < 4; ++c)
            b += (l.lo[c].capacity() + l.hi[c].capacity()) * sizeof(float);
    return b;
}

Envelope MinMaxPyramid::query(const SampleStore& s, double t0, double t1, int columns) const {
    Envelope e;
    columns = std::max(columns, 1);
    const std::size_t n = s.size();
    if (n == 0 || !(t1 > t0)) return e;
    std::size_t i0 = s.time().lowerBound(t0), i1 = s.time().lowerBound(t1);
    const std::size_t count = i1 - i0;
    const SampleColumn& x = s.x();
    const SampleColumn& y = s.y();
    const SampleColumn& z = s.z();
    const SampleColumn* axis[3] = {&x, &y, &z};
    auto magnitude = [&](std::size_t i) {
        const float xi = x[i], yi = y[i], zi = z[i];
        return std::sqrt(xi * xi + yi * yi + zi * zi);
    };
    if (count <= static_cast<std::size_t>(2 * columns)) {
        // Few enough to draw each sample; one more each side so lines reach the edges.
        e.raw = true;
        const std::size_t from = i0 > 0 ? i0 - 1 : 0, to = std::min(n, i1 + 1);
        for (std::size_t i = from; i < to; ++i) {
            e.timeS.push_back(s.time().at(i));
            for (int c = 0; c < 3; ++c) {
                e.lo[c].push_back((*axis[c])[i]);
                e.hi[c].push_back((*axis[c])[i]);
            }
            e.lo[kMagnitude].push_back(magnitude(i));
            e.hi[kMagnitude].push_back(magnitude(i));
        }
        return e;
    }
    const double perColumn = static_cast<double>(count) / columns;
    // The coarsest level whose buckets still fit in a column; below the base, raw samples.
    const Level* level = nullptr;
    for (const Level& l : levels_)
        if (static_cast<double>(l.bucket) <= perColumn) level = &l;
    for (int col = 0; col < columns; ++col) {
        const std::size_t from = i0 + static_cast<std::size_t>(col * perColumn);
        const std::size_t to = std::min(i1, i0 + static_cast<std::size_t>((col + 1) * perColumn));
        if (to <= from) continue;
        e.timeS.push_back(s.time().at(from));
        float lo[4] = {1e30f, 1e30f, 1e30f, 1e30f}, hi[4] = {-1e30f, -1e30f, -1e30f, -1e30f};
        if (level) {
            const std::size_t b0 = from / level->bucket,
                              b1 = std::max(b0 + 1, (to + level->bucket - 1) / level->bucket);
            for (int c = 0; c < 4; ++c) {
                const std::size_t end = std::min(b1, level->lo[c].size());
                lo[c] = *std::min_element(level->lo[c].begin() + static_cast<std::ptrdiff_t>(b0),
                                          level->lo[c].begin() + static_cast<std::ptrdiff_t>(end));
                hi[c] = *std::max_element(level->hi[c].begin() + static_cast<std::ptrdiff_t>(b0),
                                          level->hi[c].begin() + static_cast<std::ptrdiff_t>(end));
            }
        } else {
            for (std::size_t i = from; i < to; ++i) {
                for (int c = 0; c < 3; ++c) {
                    lo[c] = std::min(lo[c], (*axis[c])[i]);
                    hi[c] = std::max(hi[c], (*axis[c])[i]);
                }
                const float m = magnitude(i);
                lo[kMagnitude] = std::min(lo[kMagnitude], m);
                hi[kMagnitude] = std::max(hi[kMagnitude], m);
            }
        }
        for (int c = 0; c < 4; ++c) {
            e.lo[c].push_back(lo[c]);
            e.hi[c].push_back(hi[c]);
        }
    }
    return e;
}

}  // namespace accelcal
