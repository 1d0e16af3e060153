// SPDX-License-Identifier: GPL-3.0-or-later
#include "array_samples.h"

#include <algorithm>
#include <cmath>

#include "accelcal/error.h"

namespace accelcal::python {

namespace {
constexpr std::size_t kChunkSamples = 1 << 16;

template <typename T>
void appendTo(std::vector<T>& to, const std::vector<T>& from) {
    to.insert(to.end(), from.begin(), from.end());
}
}  // namespace

SampleColumns readColumns(const std::string& path, const ReadOptions& options,
                          const Progress& progress) {
    const std::unique_ptr<SampleReader> reader = openRecording(path, options);
    SampleColumns c;
    const bool withTemperature = reader->info().hasTemperature;
    // Room for the whole file at once, so that appending never copies; room left unused
    // is never touched, so it takes no memory.
    if (const std::uint64_t n = reader->estimatedSamples(); n > 0) {
        c.timeS.reserve(n), c.x.reserve(n), c.y.reserve(n), c.z.reserve(n);
        if (withTemperature) c.temperatureC.reserve(n);
    }
    SampleChunk chunk;
    while (reader->read(chunk)) {
        progress.checkCancel();
        appendTo(c.timeS, chunk.timeS);
        appendTo(c.x, chunk.x), appendTo(c.y, chunk.y), appendTo(c.z, chunk.z);
        if (!chunk.temperatureC.empty()) appendTo(c.temperatureC, chunk.temperatureC);
        progress.update(reader->fractionRead(), "reading");
    }
    c.info = reader->info();
    if (c.temperatureC.size() != c.timeS.size()) c.temperatureC.clear();
    return c;
}

ArraySampleReader::ArraySampleReader(RecordingInfo info, const double* timeS, const float* x,
                                     const float* y, const float* z, const float* temperatureC,
                                     std::size_t n)
    : info_(std::move(info)),
      timeS_(timeS),
      x_(x),
      y_(y),
      z_(z),
      temperatureC_(temperatureC),
      n_(n) {
    info_.hasTemperature = temperatureC != nullptr;
}

bool ArraySampleReader::read(SampleChunk& chunk) {
    chunk.clear();
    if (next_ >= n_) return false;
    const std::size_t from = next_, to = std::min(n_, next_ + kChunkSamples);
    chunk.timeS.assign(timeS_ + from, timeS_ + to);
    chunk.x.assign(x_ + from, x_ + to);
    chunk.y.assign(y_ + from, y_ + to);
    chunk.z.assign(z_ + from, z_ + to);
    if (temperatureC_) chunk.temperatureC.assign(temperatureC_ + from, temperatureC_ + to);
    next_ = to;
    return true;
}

RecordingInfo infoForArrays(const std::string& name, const double* timeS, std::size_t n,
                            bool hasTemperature, const std::string& timeZone) {
    if (n < 2) throw Error(name, "", "a recording needs at least two samples");
    std::vector<double> steps(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
        steps[i - 1] = timeS[i] - timeS[i - 1];
        if (!(steps[i - 1] > 0))
            throw Error(name, "sample " + std::to_string(i),
                        "the times do not increase (" + std::to_string(timeS[i - 1]) + " s, then " +
                            std::to_string(timeS[i]) + " s)",
                        "sort the samples by time and drop repeated times");
    }
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    RecordingInfo info;
    info.path = name;
    info.format = "arrays";
    info.nominalRateHz = 1 / steps[steps.size() / 2];
    info.rateSource = "the median step of the times";
    info.firstSampleS = timeS[0];
    info.timeZone = timeZone;
    info.hasTemperature = hasTemperature;
    info.units = "g";
    info.timeFormat = TimeFormat::UnixSeconds;
    info.timeDecimals = 9;
    return info;
}

}  // namespace accelcal::python
