// SPDX-License-Identifier: GPL-3.0-or-later
// What every SampleReader promises of the samples it hands out (recording.h), checked
// while reading to the end: by the fuzz targets and by the bad-input corpus. Header
// only and Qt-free, so that the fuzz targets need nothing but the core.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "accelcal/recording.h"

namespace accelcal::test {

struct ReadToTheEnd {
    std::size_t samples = 0;
    std::string broken;  // the first promise broken, "" when none
};

/// Reads reader to the end (stopping at the first broken promise). Errors the reader
/// throws pass through.
inline ReadToTheEnd readToTheEnd(SampleReader& reader) {
    ReadToTheEnd r;
    SampleChunk chunk;
    double lastTimeS = -INFINITY;
    auto broken = [&r](const char* what) {
        r.broken = what;
        return r;
    };
    while (reader.read(chunk)) {
        const std::size_t n = chunk.size();
        if (n == 0) return broken("read() returned true with an empty chunk");
        if (chunk.x.size() != n || chunk.y.size() != n || chunk.z.size() != n)
            return broken("axes of different lengths");
        if (chunk.temperatureC.size() != (reader.info().hasTemperature ? n : 0))
            return broken("temperature of the wrong length");
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(chunk.timeS[i])) return broken("a time that is not finite");
            if (chunk.timeS[i] < lastTimeS) return broken("times out of order");
            lastTimeS = chunk.timeS[i];
            if (!std::isfinite(chunk.x[i]) || !std::isfinite(chunk.y[i]) ||
                !std::isfinite(chunk.z[i]))
                return broken("an acceleration that is not finite");
        }
        const double fraction = reader.fractionRead();
        if (!(fraction >= 0 && fraction <= 1.000001)) return broken("fractionRead() outside 0..1");
        r.samples += n;
    }
    if (!chunk.empty()) return broken("read() returned false with samples in the chunk");
    return r;
}

}  // namespace accelcal::test
