// SPDX-License-Identifier: GPL-3.0-or-later
// The in-memory recording of the desktop application: compressed times, replay, the
// overview pyramid, and loading in one pass.
#include <QtTest>

#include <cmath>
#include <random>

#include "accelcal/error.h"
#include "accelcal/loaded_recording.h"
#include "accelcal/memory_budget.h"
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "test_support.h"

using namespace accelcal;

class SampleStoreTest : public QObject {
    Q_OBJECT

    // A simulated recording of this many days at 25 Hz, as dir/day.cwa.
    static std::string simulatedCwa(const QTemporaryDir& dir, double days) {
        const std::string path = dir.filePath("day.cwa").toStdString();
        SimulationOptions o;
        o.days = days;
        o.rateHz = 25;
        SimulatedRecording source(o);
        test::writeCwa(source, path);
        return path;
    }

private slots:
    void timeAxisIsExactForEvenRunsAndFindsTimes() {
        std::vector<double> t;
        for (int i = 0; i < 100000; ++i)
            t.push_back(1000.0 + i * 0.01 + (i >= 50000 ? 30.0 : 0.0));  // one gap
        TimeAxis axis(0.002);
        axis.append(t.data(), 1000);
        axis.append(t.data() + 1000, t.size() - 1000);
        QCOMPARE(axis.size(), t.size());
        QCOMPARE(axis.runs(), std::size_t(2));
        for (std::size_t i = 0; i < t.size(); i += 997)
            QVERIFY(std::fabs(axis.at(i) - t[i]) < 1e-9);
        for (double q :
             {999.0, 1000.0, 1000.005, 1250.0, 1499.995, 1520.0, 1530.0, 1530.004, 2000.0}) {
            const std::size_t brute =
                static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), q) - t.begin());
            QCOMPARE(axis.lowerBound(q), brute);
        }
    }

    void timeAxisHoldsRoundedTimesWithinTolerance() {
        // 30 Hz written to the millisecond: the jitter stays within the tolerance in few runs.
        std::vector<double> t;
        for (int i = 0; i < 300000; ++i)
            t.push_back(std::round((5000.0 + i / 30.0) * 1000) / 1000);
        TimeAxis axis(0.002);
        axis.append(t.data(), t.size());
        double worst = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            worst = std::max(worst, std::fabs(axis.at(i) - t[i]));
        qInfo("300k samples at 30 Hz rounded to 1 ms: %zu runs, worst time error %.2g s",
              axis.runs(), worst);
        QVERIFY(worst <= 0.002);
        QVERIFY(axis.runs() < 100);
    }

    // A recording that does not fit the memory budget is refused: before reading when
    // the file's size tells (.cwa), part way when it cannot (.cwa.gz), never half-loaded.
    void aRecordingLargerThanTheBudgetIsRefused() {
        QTemporaryDir dir;
        const std::string path = simulatedCwa(dir, 1);
        const std::uint64_t needs = bytesToHold(86400 * 25, true);
        for (const std::string& file : {path, path + ".gz"}) {
            if (file != path)
                QVERIFY(
                    QProcess::execute(
                        "sh", {"-c", QString("gzip -kf '%1'").arg(QString::fromStdString(path))}) ==
                    0);
            try {
                loadRecording(file, ReadOptions{}, FeatureOptions{}, {}, needs / 3);
                QFAIL("loaded although larger than the budget");
            } catch (const Error& e) {
                const std::string m = e.what();
                // (From gzip, the size is extrapolated from the part read.)
                const char* count = file == path ? "its 2 million samples" : "million samples";
                QVERIFY2(m.find(file) == 0 && m.find("too large to show") != std::string::npos &&
                             m.find(count) != std::string::npos &&
                             m.find("accelcal-cli") != std::string::npos,
                         m.c_str());
            }
            QVERIFY(loadRecording(file, ReadOptions{}, FeatureOptions{}, {}, needs * 2) != nullptr);
        }
        // What the system leaves: some memory, and no more than it has.
        const std::uint64_t free = availableMemoryBytes();
        QVERIFY(free > (64u << 20));
        qInfo("available to this process: %s", formatBytes(free).c_str());
    }

    void loadsOnceAndRecomputesFeaturesFromMemory() {
        QTemporaryDir dir;
        const std::string path = simulatedCwa(dir, 0.5);
        const auto loaded = loadRecording(path, ReadOptions{}, FeatureOptions{});
        QCOMPARE(loaded->store.size(), std::size_t(0.5 * 86400 * 25));
        QCOMPARE(loaded->info.format, std::string("cwa"));
        // The features of the load and those recomputed from memory agree.
        const FeatureSet again = recomputeFeatures(*loaded, FeatureOptions{});
        QCOMPARE(again.windows.size(), loaded->features.windows.size());
        for (std::size_t w = 0; w < again.windows.size(); ++w) {
            QCOMPARE(again.windows[w].samples, loaded->features.windows[w].samples);
            for (int a = 0; a < 3; ++a)
                QVERIFY(std::fabs(again.windows[w].sdG[a] - loaded->features.windows[w].sdG[a]) <
                        1e-9);
            QVERIFY(std::fabs(again.windows[w].meanTemperatureC -
                              loaded->features.windows[w].meanTemperatureC) < 0.006);
        }
        FeatureOptions five;
        five.windowS = 5;
        QCOMPARE(recomputeFeatures(*loaded, five).windows.size(),
                 2 * loaded->features.windows.size());
        qInfo("12 h at 25 Hz: %.1f MB in memory (%zu time runs)", loaded->bytes() / 1e6,
              loaded->store.time().runs());
        QVERIFY(loaded->bytes() <
                16 * loaded->store.size() + 1000000);  // 12 B of samples, 2 of temperature
    }

    void overviewKeepsEverySpike() {
        SampleStore store;
        SampleChunk c;
        std::mt19937 rng(1);
        std::normal_distribution<float> noise(0, 0.004f);
        for (int i = 0; i < 2000000; ++i) {
            c.timeS.push_back(i * 0.01);
            c.x.push_back(noise(rng));
            c.y.push_back(i == 1234567 ? 5.0f : noise(rng));  // one spike
            c.z.push_back(1 + noise(rng));
        }
        store.append(c);
        MinMaxPyramid pyramid;
        pyramid.build(store);
        QVERIFY(pyramid.levels() > 3);
        for (double span : {20000.0, 2000.0, 200.0, 20.0}) {
            const double t0 = 12345.67 - span / 2;
            const Envelope e = pyramid.query(store, t0, t0 + span, 800);
            QVERIFY(e.timeS.size() <= 1602);
            const float top = *std::max_element(e.hi[kY].begin(), e.hi[kY].end());
            QCOMPARE(top, 5.0f);
            QVERIFY(std::is_sorted(e.timeS.begin(), e.timeS.end()));
        }
        // Zoomed in to a few hundred samples: the samples themselves.
        const Envelope raw = pyramid.query(store, 12345.0, 12347.0, 800);
        QVERIFY(raw.raw);
        QCOMPARE(raw.timeS.size(), std::size_t(202));
        QCOMPARE(raw.hi[kY][1 + 67], 5.0f);
        // The envelope bounds every sample of its column.
        const Envelope mid = pyramid.query(store, 1000, 1100, 100);
        for (std::size_t k = 0; k < mid.timeS.size(); ++k) {
            const std::size_t i = store.time().lowerBound(mid.timeS[k]);
            QVERIFY(mid.lo[kZ][k] <= store.z()[i] && store.z()[i] <= mid.hi[kZ][k]);
        }
    }
};

QTEST_APPLESS_MAIN(SampleStoreTest)
#include "test_sample_store.moc"
