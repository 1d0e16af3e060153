// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "accelcal/error.h"

namespace accelcal {

std::size_t FeatureSet::completeWindows() const {
    return static_cast<std::size_t>(
        std::count_if(windows.begin(), windows.end(), [](const Window& w) { return w.complete; }));
}

FeatureExtractor::FeatureExtractor(const FeatureOptions& options, double nominalRateHz,
                                   bool hasTemperature)
    : options_(options) {
    if (!(options.windowS > 0)) throw Error("", "", "the window length must be positive");
    if (!(nominalRateHz > 0))
        throw Error("", "", "the sample rate is unknown", "give the rate of the recording");
    set_.windowS = options.windowS;
    set_.hasTemperature = hasTemperature;
    set_.timeline.nominalRateHz = nominalRateHz;
    periodS_ = 1.0 / nominalRateHz;
    gapS_ = options.gapPeriods * periodS_;
}

double FeatureExtractor::windowEndS() const {
    return gridStartS_ + static_cast<double>(windowIndex_ + 1) * options_.windowS;
}

void FeatureExtractor::startWindow(double timeS) {
    windowIndex_ = static_cast<std::int64_t>(std::floor((timeS - gridStartS_) / options_.windowS));
    // Guard against rounding putting the sample just before its window's start.
    while (gridStartS_ + static_cast<double>(windowIndex_ + 1) * options_.windowS <= timeS)
        ++windowIndex_;
    while (windowIndex_ > 0 &&
           gridStartS_ + static_cast<double>(windowIndex_) * options_.windowS > timeS)
        --windowIndex_;
    count_ = 0;
    temperatureCount_ = 0;
    windowTouchedByGap_ = false;
    for (int a = 0; a < 3; ++a)
        sum_[a] = sumSq_[a] = 0;
    sumMagnitude_ = sumTemperature_ = 0;
}

void FeatureExtractor::closeWindow() {
    if (count_ == 0) return;
    Window w;
    w.startS = gridStartS_ + static_cast<double>(windowIndex_) * options_.windowS;
    const double n = count_;
    for (int a = 0; a < 3; ++a) {
        w.meanG[a] = shift_[a] + sum_[a] / n;
        const double var = count_ > 1 ? (sumSq_[a] - sum_[a] * sum_[a] / n) / (n - 1) : 0.0;
        w.sdG[a] = std::sqrt(std::max(var, 0.0));
        w.minG[a] = min_[a];
        w.maxG[a] = max_[a];
    }
    w.meanMagnitudeG = sumMagnitude_ / n;
    if (set_.hasTemperature && temperatureCount_ > 0)
        w.meanTemperatureC = sumTemperature_ / temperatureCount_;
    w.samples = count_;
    // Whether it holds enough samples is judged at the end, against the measured rate.
    w.complete = !windowTouchedByGap_;
    set_.windows.push_back(w);
}

void FeatureExtractor::add(const SampleChunk& chunk) {
    const std::size_t n = chunk.size();
    const double* t = chunk.timeS.data();
    const float* x = chunk.x.data();
    const float* y = chunk.y.data();
    const float* z = chunk.z.data();
    const bool withT = set_.hasTemperature && chunk.temperatureC.size() == n;
    const float* temp = withT ? chunk.temperatureC.data() : nullptr;
    Timeline& tl = set_.timeline;

    std::size_t i = 0;
    while (i < n) {
        // Slow path for sample i: the first sample, a gap before it, or a new window.
        if (tl.samples == 0) {
            tl.firstS = t[i];
            gridStartS_ = t[i];
            startWindow(t[i]);
        } else {
            const double step = t[i] - previousS_;
            if (!(step >= 0))
                throw Error("", "at " + std::to_string(t[i]) + " s",
                            "time goes backwards (" + std::to_string(step) + " s)");
            const bool gap = step > gapS_;
            if (gap) {
                tl.gaps.push_back({previousS_, step});
                tl.gapTotalS += step;
                windowTouchedByGap_ = true;  // the window holding the sample before the gap
            } else {
                measuredSpanS_ += step;
                ++measuredSteps_;
            }
            if (t[i] >= windowEndS()) {
                closeWindow();
                startWindow(t[i]);
                if (gap) windowTouchedByGap_ = true;  // and the one holding the sample after
            }
        }
        if (count_ == 0) {
            shift_[0] = min_[0] = max_[0] = x[i];
            shift_[1] = min_[1] = max_[1] = y[i];
            shift_[2] = min_[2] = max_[2] = z[i];
        }
        // Fast path: the run of samples from i that stays in this window without a gap.
        const double end = windowEndS();
        std::size_t j = i + 1;
        while (j < n && t[j] < end) {
            const double step = t[j] - t[j - 1];
            if (!(step >= 0 && step <= gapS_)) break;
            ++j;
        }
        const double sx = shift_[0], sy = shift_[1], sz = shift_[2];
        double s0 = 0, s1 = 0, s2 = 0, q0 = 0, q1 = 0, q2 = 0, m = 0, tt = 0;
#pragma omp simd reduction(+ : s0, s1, s2, q0, q1, q2, m)
        for (std::size_t k = i; k < j; ++k) {
            const double vx = x[k], vy = y[k], vz = z[k];
            const double dx = vx - sx, dy = vy - sy, dz = vz - sz;
            s0 += dx;
            s1 += dy;
            s2 += dz;
            q0 += dx * dx;
            q1 += dy * dy;
            q2 += dz * dz;
            m += std::sqrt(vx * vx + vy * vy + vz * vz);
        }
        for (int a = 0; a < 3; ++a) {
            const float* v = a == 0 ? x : a == 1 ? y : z;
            float lo = min_[a], hi = max_[a];
#pragma omp simd reduction(min : lo) reduction(max : hi)
            for (std::size_t k = i; k < j; ++k) {
                lo = v[k] < lo ? v[k] : lo;
                hi = v[k] > hi ? v[k] : hi;
            }
            min_[a] = lo;
            max_[a] = hi;
        }
        std::uint32_t tn = 0;
        if (temp) {
            const float lo = static_cast<float>(options_.lowestTemperatureC);
            const float hi = static_cast<float>(options_.highestTemperatureC);
#pragma omp simd reduction(+ : tt, tn)
            for (std::size_t k = i; k < j; ++k) {
                const bool plausible = temp[k] >= lo && temp[k] <= hi;  // false for NaN too
                tt += plausible ? temp[k] : 0.0f;
                tn += plausible ? 1u : 0u;
            }
            tl.implausibleTemperatures += (j - i) - tn;
        }
        sum_[0] += s0;
        sum_[1] += s1;
        sum_[2] += s2;
        sumSq_[0] += q0;
        sumSq_[1] += q1;
        sumSq_[2] += q2;
        sumMagnitude_ += m;
        sumTemperature_ += tt;
        temperatureCount_ += tn;
        count_ += static_cast<std::uint32_t>(j - i);
        measuredSpanS_ += t[j - 1] - t[i];
        measuredSteps_ += j - 1 - i;
        tl.samples += j - i;
        previousS_ = t[j - 1];
        i = j;
    }
    if (tl.samples) tl.lastS = previousS_;
}

void FeatureExtractor::reserveFor(std::uint64_t samples) {
    const double perWindow = options_.windowS / periodS_;
    if (!(perWindow >= 1)) return;
    const double windows = static_cast<double>(samples) / perWindow * 1.02 + 16;
    set_.windows.reserve(static_cast<std::size_t>(std::min(windows, 1e8)));
}

// A window is complete when no gap touches it and it holds the samples its length
// implies at the rate the recording's own times show: an AX3 whose clock runs 2.4 %
// slow gives 976 samples in 10 s, not the nominal 1,000, and all of them are good.
void FeatureExtractor::judgeCompleteness() {
    Timeline& tl = set_.timeline;
    const double expected = options_.windowS * tl.measuredRateHz;
    for (Window& w : set_.windows)
        w.complete = w.complete && w.samples >= options_.minFillFraction * expected;
    const double off = tl.measuredRateHz / tl.nominalRateHz - 1;
    if (std::fabs(off) > 0.005) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "The samples come at %.4g Hz, %.1f %% %s the nominal %.4g Hz: windows were "
                      "judged against "
                      "the measured rate.",
                      tl.measuredRateHz, std::fabs(off) * 100, off < 0 ? "below" : "above",
                      tl.nominalRateHz);
        tl.notes.push_back(buf);
    }
}

FeatureSet FeatureExtractor::finish() {
    closeWindow();
    count_ = 0;
    Timeline& tl = set_.timeline;
    tl.measuredRateHz = measuredSpanS_ > 0 ? static_cast<double>(measuredSteps_) / measuredSpanS_
                                           : tl.nominalRateHz;
    judgeCompleteness();
    if (tl.implausibleTemperatures) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "%llu temperature readings (%.2g %% of the samples) outside %.0f to %.0f °C "
                      "were left out of "
                      "the windows' temperatures.",
                      static_cast<unsigned long long>(tl.implausibleTemperatures),
                      100.0 * static_cast<double>(tl.implausibleTemperatures) /
                          static_cast<double>(tl.samples),
                      options_.lowestTemperatureC, options_.highestTemperatureC);
        tl.notes.push_back(buf);
    }
    return std::move(set_);
}

std::vector<std::string> recordingNotes(const RecordingInfo& info, const Timeline& timeline) {
    std::vector<std::string> notes = info.notes;
    notes.insert(notes.end(), timeline.notes.begin(), timeline.notes.end());
    return notes;
}

FeatureSet extractFeatures(SampleReader& reader, const FeatureOptions& options,
                           const Progress& progress) {
    const RecordingInfo& info = reader.info();
    try {
        FeatureExtractor extractor(options, info.nominalRateHz, info.hasTemperature);
        extractor.reserveFor(reader.estimatedSamples());
        SampleChunk chunk;
        progress.update(0, "reading");
        while (reader.read(chunk)) {
            extractor.add(chunk);
            progress.checkCancel();
            progress.update(reader.fractionRead(), "reading");
        }
        FeatureSet set = extractor.finish();
        if (set.timeline.samples == 0) throw Error(info.path, "", "the recording holds no samples");
        return set;
    } catch (const Error& e) {
        if (!e.file().empty()) throw;
        throw Error(info.path, e.where(), e.problem(), e.hint());
    }
}

}  // namespace accelcal
