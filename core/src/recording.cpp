// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/recording.h"

namespace accelcal {

void SampleChunk::clear() {
    timeS.clear();
    x.clear();
    y.clear();
    z.clear();
    temperatureC.clear();
    clockRuns.clear();
}

void SampleChunk::reserve(std::size_t n, bool withTemperature) {
    timeS.reserve(n);
    x.reserve(n);
    y.reserve(n);
    z.reserve(n);
    if (withTemperature) temperatureC.reserve(n);
}

}  // namespace accelcal
