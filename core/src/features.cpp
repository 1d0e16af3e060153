// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "accelcal/error.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace accelcal {

namespace {

// The sums of a run of samples are taken in kLanes running sums each, combined in a fixed
// order: the loop vectorises without -ffast-math (which would let the compiler reorder
// them as it likes), and the result is the same wherever the chunk sits in memory and
// whichever thread reads it.
constexpr std::size_t kLanes = 4;

struct Sums {
    double sum[3] = {0, 0, 0};    // of the samples minus the window's shift
    double sumSq[3] = {0, 0, 0};  // of their squares
    double magnitude = 0;         // of sqrt(x² + y² + z²)
};

double combined(const double (&lanes)[kLanes]) {
    return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
}

// Calls add(k, lane) for every k from `from` to before `to`: in turn in each lane, the
// samples left over in lane 0.
template <typename Add>
void inLanes(std::size_t from, std::size_t to, Add add) {
    std::size_t k = from;
    for (; k + kLanes <= to; k += kLanes)
        for (std::size_t lane = 0; lane < kLanes; ++lane)
            add(k + lane, lane);
    for (; k < to; ++k)
        add(k, 0);
}

#if defined(__SSE2__)
// The whole groups of kLanes samples of sumRun, two lanes to a register: the same sums,
// in the same order in each lane (GCC left the lanes' loop one sample at a time, the
// square root included; this made calibrating a .cwa week on one thread 0.88x the time).
// Returns where the samples left over start.
std::size_t sumLanesSse2(const float* const (&axis)[3], std::size_t from, std::size_t to,
                         const double (&shift)[3], double (&s)[3][kLanes], double (&q)[3][kLanes],
                         double (&m)[kLanes]) {
    static_assert(kLanes == 4);
    const __m128d zero = _mm_setzero_pd();
    __m128d sum[3][2], sumSq[3][2], magnitude[2] = {zero, zero}, shiftOf[3];
    for (int a = 0; a < 3; ++a) {
        sum[a][0] = sum[a][1] = sumSq[a][0] = sumSq[a][1] = zero;
        shiftOf[a] = _mm_set1_pd(shift[a]);
    }
    std::size_t k = from;
    for (; k + kLanes <= to; k += kLanes)
        for (int half = 0; half < 2; ++half) {
            __m128d squares = zero;
            for (int a = 0; a < 3; ++a) {
                const float* at = axis[a] + k + 2 * half;
                const __m128d v = _mm_cvtps_pd(
                    _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(at))));
                const __m128d d = _mm_sub_pd(v, shiftOf[a]);
                sum[a][half] = _mm_add_pd(sum[a][half], d);
                sumSq[a][half] = _mm_add_pd(sumSq[a][half], _mm_mul_pd(d, d));
                squares = _mm_add_pd(squares, _mm_mul_pd(v, v));
            }
            magnitude[half] = _mm_add_pd(magnitude[half], _mm_sqrt_pd(squares));
        }
    for (int half = 0; half < 2; ++half) {
        for (int a = 0; a < 3; ++a) {
            _mm_storeu_pd(&s[a][2 * half], sum[a][half]);
            _mm_storeu_pd(&q[a][2 * half], sumSq[a][half]);
        }
        _mm_storeu_pd(&m[2 * half], magnitude[half]);
    }
    return k;
}
#endif

Sums sumRun(const float* x, const float* y, const float* z, std::size_t from, std::size_t to,
            const double (&shift)[3]) {
    double s[3][kLanes] = {}, q[3][kLanes] = {}, m[kLanes] = {};
    const float* axis[3] = {x, y, z};
#if defined(__SSE2__)
    from = sumLanesSse2(axis, from, to, shift, s, q, m);
#endif
    auto add = [&](std::size_t k, std::size_t lane) {
        double squares = 0;
        for (int a = 0; a < 3; ++a) {
            const double v = axis[a][k];
            const double d = v - shift[a];
            s[a][lane] += d;
            q[a][lane] += d * d;
            squares += v * v;
        }
        m[lane] += std::sqrt(squares);
    };
    inLanes(from, to, add);
    Sums out;
    for (int a = 0; a < 3; ++a) {
        out.sum[a] = combined(s[a]);
        out.sumSq[a] = combined(q[a]);
    }
    out.magnitude = combined(m);
    return out;
}

// The temperatures within [lowest, highest] (NaN is not) of a run: their count, and
// their sum in total.
std::uint32_t sumPlausibleTemperatures(const float* temp, std::size_t from, std::size_t to,
                                       float lowest, float highest, double& total) {
    double t[kLanes] = {};
    std::uint32_t n = 0;
    auto add = [&](std::size_t k, std::size_t lane) {
        const bool plausible = temp[k] >= lowest && temp[k] <= highest;  // false for NaN too
        t[lane] += plausible ? temp[k] : 0.0f;
        n += plausible ? 1u : 0u;
    };
    inLanes(from, to, add);
    total = combined(t);
    return n;
}

}  // namespace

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
        const Sums run = sumRun(x, y, z, i, j, shift_);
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
        double tt = 0;
        if (temp) {
            tn = sumPlausibleTemperatures(temp, i, j,
                                          static_cast<float>(options_.lowestTemperatureC),
                                          static_cast<float>(options_.highestTemperatureC), tt);
            tl.implausibleTemperatures += (j - i) - tn;
        }
        for (int a = 0; a < 3; ++a) {
            sum_[a] += run.sum[a];
            sumSq_[a] += run.sumSq[a];
        }
        sumMagnitude_ += run.magnitude;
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
