// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator: deterministic by seed, realistic enough to exercise every step, and
// its CSV reads back as what it generated.
#include <QtTest>

#include <cmath>

#include "accelcal/features.h"
#include "accelcal/readers.h"
#include "accelcal/simulate.h"
#include "accelcal/stillness.h"
#include "test_support.h"

using namespace accelcal;

namespace {
std::vector<float> firstSamples(const SimulationOptions& o, std::size_t n) {
    SimulatedRecording rec(o, 4096);
    SampleChunk c;
    std::vector<float> out;
    while (out.size() < n && rec.read(c))
        out.insert(out.end(), c.x.begin(), c.x.end());
    out.resize(n);
    return out;
}
}  // namespace

class SimulatorTest : public QObject {
    Q_OBJECT
private slots:
    void sameSeedSameRecording() {
        SimulationOptions o;
        o.days = 0.5;
        o.rateHz = 10;
        QCOMPARE(firstSamples(o, 100000), firstSamples(o, 100000));
        SimulationOptions other = o;
        other.seed = 2;
        QVERIFY(firstSamples(o, 100000) != firstSamples(other, 100000));
    }

    void aDayHoldsSleepRestsWalkingAndNonWear() {
        SimulationOptions o;
        o.days = 2;
        o.rateHz = 10;
        SimulatedRecording rec(o);
        const FeatureSet f = extractFeatures(rec, FeatureOptions{});
        const SimulationSummary& s = rec.summary();
        QCOMPARE(s.samples, std::uint64_t(2 * 86400 * 10));
        QCOMPARE(s.nonWearSegments, 2);
        QVERIFY(s.stillSegments > 40);
        QVERIFY(s.movingSegments > 100);
        QVERIFY(s.minTemperatureC < 23 && s.maxTemperatureC > 32);
        const StillSelection still = selectStill(f, StillnessOptions{});
        const double fraction = double(still.windows.size()) / double(f.windows.size());
        qInfo(
            "2 days: %zu windows, %zu still (%.0f%%), %d still segments, %d moving, "
            "temperature %.1f-%.1f °C",
            f.windows.size(), still.windows.size(), fraction * 100, s.stillSegments,
            s.movingSegments, s.minTemperatureC, s.maxTemperatureC);
        QVERIFY(fraction > 0.2 && fraction < 0.8);
        // Some windows move a lot: walking swings the arm by more than 0.2 g.
        double largest = 0;
        for (const Window& w : f.windows)
            largest = std::max(largest, w.sdG[0]);
        QVERIFY(largest > 0.2);
        // Still windows sit at the noise floor (4 mg per axis).
        double sd = 0;
        for (std::uint32_t i : still.windows)
            sd += f.windows[i].sdG[2];
        sd /= double(still.windows.size());
        QVERIFY2(std::fabs(sd - 0.004 * 1.012) < 0.001, qPrintable(QString::number(sd)));
    }

    void csvReadsBackAsGenerated() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("sim.csv.gz").toStdString();
        SimulationOptions o;
        o.days = 0.05;
        o.rateHz = 30;
        writeSimulatedCsv(o, path);
        auto reader = openRecording(path);
        QCOMPARE(reader->info().timeFormat, TimeFormat::UnixSeconds);
        QCOMPARE(reader->info().timeDecimals, 4);
        QVERIFY(reader->info().hasTemperature);
        SimulatedRecording rec(o);
        SampleChunk a, b;
        std::size_t n = 0;
        std::size_t ai = 0, bi = 0;
        bool moreA = true, moreB = true;
        while (true) {
            if (ai == a.size()) {
                moreA = reader->read(a);
                ai = 0;
            }
            if (bi == b.size()) {
                moreB = rec.read(b);
                bi = 0;
            }
            if (!moreA || !moreB) break;
            QVERIFY(std::fabs(a.timeS[ai] - b.timeS[bi]) < 6e-5);
            QVERIFY(std::fabs(a.x[ai] - b.x[bi]) < 5.1e-5);
            QVERIFY(std::fabs(a.temperatureC[ai] - b.temperatureC[bi]) < 5.1e-3);
            ++ai, ++bi, ++n;
        }
        QCOMPARE(moreA, moreB);
        QCOMPARE(n, std::size_t(0.05 * 86400 * 30));
    }
};

QTEST_APPLESS_MAIN(SimulatorTest)
#include "test_simulator.moc"
