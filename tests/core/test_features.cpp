// SPDX-License-Identifier: GPL-3.0-or-later
// Window features: exact means and sample SDs, chunk boundaries that do not matter,
// gaps and incomplete windows excluded, temperature means.
#include <QtTest>

#include <cmath>
#include <numeric>

#include "accelcal/error.h"
#include "accelcal/features.h"
#include "accelcal/simulate.h"

using namespace accelcal;

namespace {

// A recording built sample by sample: 25 Hz, a known pattern, optional gaps.
SampleChunk pattern(std::size_t n, double rateHz, double gapAtS = -1, double gapS = 0) {
    SampleChunk c;
    for (std::size_t i = 0; i < n; ++i) {
        double t = 1000.0 + static_cast<double>(i) / rateHz;
        if (gapAtS >= 0 && t - 1000.0 >= gapAtS) t += gapS;
        c.timeS.push_back(t);
        c.x.push_back(static_cast<float>(0.1 + 0.01 * std::sin(0.37 * i)));
        c.y.push_back(static_cast<float>(-0.2 + 0.003 * ((i * 7) % 5)));
        c.z.push_back(static_cast<float>(0.97 + 0.002 * std::cos(1.1 * i)));
        c.temperatureC.push_back(static_cast<float>(25 + 0.001 * i));
    }
    return c;
}

SampleChunk slice(const SampleChunk& c, std::size_t from, std::size_t to) {
    SampleChunk s;
    s.timeS.assign(c.timeS.begin() + from, c.timeS.begin() + to);
    s.x.assign(c.x.begin() + from, c.x.begin() + to);
    s.y.assign(c.y.begin() + from, c.y.begin() + to);
    s.z.assign(c.z.begin() + from, c.z.begin() + to);
    s.temperatureC.assign(c.temperatureC.begin() + from, c.temperatureC.begin() + to);
    return s;
}

FeatureSet features(const SampleChunk& c, std::size_t chunkSize, double rateHz = 25) {
    FeatureExtractor fx(FeatureOptions{}, rateHz, true);
    for (std::size_t i = 0; i < c.size(); i += chunkSize)
        fx.add(slice(c, i, std::min(c.size(), i + chunkSize)));
    return fx.finish();
}

}  // namespace

class FeaturesTest : public QObject {
    Q_OBJECT
private slots:
    void meansAndSampleSdAreExact() {
        const SampleChunk c = pattern(2500, 25);  // 100 s: ten full windows
        const FeatureSet f = features(c, 1 << 20);
        QCOMPARE(f.windows.size(), std::size_t(10));
        for (std::size_t w = 0; w < 10; ++w) {
            const Window& win = f.windows[w];
            QCOMPARE(win.samples, 250u);
            QVERIFY(win.complete);
            QCOMPARE(win.startS, 1000.0 + 10.0 * w);
            const std::vector<float>* axes[3] = {&c.x, &c.y, &c.z};
            for (int a = 0; a < 3; ++a) {
                // Two-pass reference in long double.
                long double mean = 0, ss = 0;
                for (std::size_t i = w * 250; i < (w + 1) * 250; ++i)
                    mean += (*axes[a])[i];
                mean /= 250;
                for (std::size_t i = w * 250; i < (w + 1) * 250; ++i)
                    ss += ((*axes[a])[i] - mean) * ((*axes[a])[i] - mean);
                const double sd = std::sqrt(static_cast<double>(ss / 249));
                QVERIFY(std::fabs(win.meanG[a] - static_cast<double>(mean)) < 1e-12);
                QVERIFY(std::fabs(win.sdG[a] - sd) < 1e-12);
                const auto first = axes[a]->begin() + static_cast<long>(w * 250),
                           last = first + 250;
                QCOMPARE(win.minG[a], *std::min_element(first, last));
                QCOMPARE(win.maxG[a], *std::max_element(first, last));
            }
            double temp = 0, mag = 0;
            for (std::size_t i = w * 250; i < (w + 1) * 250; ++i) {
                temp += c.temperatureC[i];
                mag += std::sqrt(double(c.x[i]) * c.x[i] + double(c.y[i]) * c.y[i] +
                                 double(c.z[i]) * c.z[i]);
            }
            QVERIFY(std::fabs(win.meanTemperatureC - temp / 250) < 1e-9);
            QVERIFY(std::fabs(win.meanMagnitudeG - mag / 250) < 1e-12);
        }
        QCOMPARE(f.timeline.samples, std::uint64_t(2500));
        QVERIFY(std::fabs(f.timeline.measuredRateHz - 25) < 1e-9);
        QVERIFY(f.timeline.gaps.empty());
    }

    void chunkBoundariesDoNotMatter() {
        const SampleChunk c = pattern(5003, 25);
        const FeatureSet whole = features(c, 1 << 20);
        for (std::size_t size : {1, 7, 250, 251, 4096}) {
            const FeatureSet parts = features(c, size);
            QCOMPARE(parts.windows.size(), whole.windows.size());
            for (std::size_t w = 0; w < whole.windows.size(); ++w) {
                QCOMPARE(parts.windows[w].samples, whole.windows[w].samples);
                for (int a = 0; a < 3; ++a) {
                    QVERIFY(std::fabs(parts.windows[w].meanG[a] - whole.windows[w].meanG[a]) <
                            1e-12);
                    QVERIFY(std::fabs(parts.windows[w].sdG[a] - whole.windows[w].sdG[a]) < 1e-12);
                    QCOMPARE(parts.windows[w].minG[a], whole.windows[w].minG[a]);
                    QCOMPARE(parts.windows[w].maxG[a], whole.windows[w].maxG[a]);
                }
            }
        }
    }

    void lastPartialWindowIsIncomplete() {
        const FeatureSet f = features(pattern(2600, 25), 1000);  // 104 s
        QCOMPARE(f.windows.size(), std::size_t(11));
        QCOMPARE(f.windows.back().samples, 100u);
        QVERIFY(!f.windows.back().complete);
        QCOMPARE(f.completeWindows(), std::size_t(10));
    }

    void windowsTouchedByAGapAreExcluded() {
        // 200 s at 25 Hz with 3.5 s missing at t = 45 s: the gap falls inside window 4 and
        // shifts everything after it.
        const FeatureSet f = features(pattern(5000, 25, 45.0, 3.5), 333);
        QCOMPARE(f.timeline.gaps.size(), std::size_t(1));
        QVERIFY(std::fabs(f.timeline.gaps[0].durationS - 3.54) < 1e-6);
        QVERIFY(std::fabs(f.timeline.gapTotalS - 3.54) < 1e-6);
        for (const Window& w : f.windows) {
            const double end = w.startS + 10;
            const bool touches = w.startS < 1048.5 && end > 1044.96;
            if (touches) QVERIFY2(!w.complete, qPrintable(QString::number(w.startS)));
        }
        QVERIFY(f.windows[3].complete);
        QVERIFY(!f.windows[4].complete);
        QVERIFY(f.windows[6].complete);
        // Samples per second outside the gap are still 25.
        QVERIFY(std::fabs(f.timeline.measuredRateHz - 25) < 1e-6);
    }

    // A gap of 2.5 sample periods across a window boundary costs each window one sample
    // or two (a 99 % fill, which would pass), yet both windows it touches are incomplete:
    // the one before it and the one after.
    void aShortGapAcrossABoundaryMakesBothWindowsIncomplete() {
        const FeatureSet f = features(pattern(5000, 25, 50.0, 0.06), 333);
        QCOMPARE(f.timeline.gaps.size(), std::size_t(1));
        QVERIFY(std::fabs(f.timeline.gaps[0].durationS - 0.1) < 1e-6);
        QVERIFY(std::fabs(f.windows[4].startS - 1040) < 1e-9);
        QVERIFY(f.windows[4].samples >= 249 && f.windows[5].samples >= 248);
        QVERIFY(f.windows[3].complete);
        QVERIFY(!f.windows[4].complete);  // holds the sample before the gap
        QVERIFY(!f.windows[5].complete);  // and the one after it
        QVERIFY(f.windows[6].complete);
    }

    void aSmallJitterIsNoGap() {
        SampleChunk c = pattern(1000, 25);
        for (std::size_t i = 1; i < c.size(); i += 2)
            c.timeS[i] += 0.01;  // ±10 ms
        const FeatureSet f = features(c, 100);
        QVERIFY(f.timeline.gaps.empty());
        QCOMPARE(f.completeWindows(), std::size_t(4));
    }

    void timeGoingBackwardsIsAnError() {
        SampleChunk c = pattern(100, 25);
        c.timeS[50] = c.timeS[10];
        FeatureExtractor fx(FeatureOptions{}, 25, true);
        QVERIFY_THROWS_EXCEPTION(Error, fx.add(c));
    }

    void extractFeaturesReportsProgressAndCancels() {
        SimulationOptions o;
        o.days = 0.1;
        o.rateHz = 10;
        SimulatedRecording rec(o, 1000);
        std::atomic<bool> cancel{false};
        int reports = 0;
        Progress p;
        p.cancel = &cancel;
        p.report = [&](double fraction, std::string_view) {
            if (++reports == 5) cancel = true;
            QVERIFY(fraction >= 0 && fraction <= 1);
        };
        QVERIFY_THROWS_EXCEPTION(Cancelled, extractFeatures(rec, FeatureOptions{}, p));
        QCOMPARE(reports, 5);
    }
};

QTEST_APPLESS_MAIN(FeaturesTest)
#include "test_features.moc"
