// SPDX-License-Identifier: GPL-3.0-or-later
// The in-memory recording of the desktop application: compressed times, replay, the
// overview pyramid, and loading in one pass.
#include <QtTest>

#include <bit>
#include <cmath>
#include <cstdio>
#include <functional>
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

    // Every bucket of a preview holds the exact minimum and maximum of its samples in
    // the store, and the time of its first; returns the number of buckets.
    static std::size_t checkPreview(const LoadPreview::Snapshot& p, const SampleStore& store) {
        const SampleColumn* axis[3] = {&store.x(), &store.y(), &store.z()};
        const std::size_t n = store.size(), bucket = p.bucketSamples;
        if (p.timeS.size() != (n + bucket - 1) / bucket) return 0;
        for (std::size_t b = 0; b < p.timeS.size(); ++b) {
            if (p.timeS[b] != store.time().at(b * bucket)) return 0;
            for (int a = 0; a < 3; ++a) {
                float lo = INFINITY, hi = -INFINITY;
                for (std::size_t i = b * bucket; i < std::min(n, (b + 1) * bucket); ++i)
                    if (!std::isnan((*axis[a])[i])) {
                        lo = std::min(lo, (*axis[a])[i]);
                        hi = std::max(hi, (*axis[a])[i]);
                    }
                if (p.lo[a][b] != lo || p.hi[a][b] != hi) return 0;
            }
        }
        return p.timeS.size();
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
        // 6 B of codes (.cwa counts); the temperature mostly in pages of one value.
        qInfo("temperature: %.0f %% of its pages as runs, %.3f bytes a sample",
              100 * loaded->store.temperature().runFraction(),
              double(loaded->store.temperature().bytes()) / loaded->store.size());
        QCOMPARE(loaded->store.temperature().runFraction(), 1.0);
        QVERIFY(loaded->bytes() < 7 * loaded->store.size() + 1000000);
    }

    // Values as each source makes them, appended in uneven pieces, come back bit for bit;
    // pages whose values are 16-bit codes times a step are held in 2 bytes a value.
    void aColumnGivesBackEveryValueBitForBit() {
        std::mt19937 rng(7);
        std::uniform_int_distribution<int> counts10(-512, 511), counts12(-2048, 2047),
            counts16(-32767, 32767);
        std::normal_distribution<double> g(0, 1.5);
        struct Case {
            const char* what;
            std::function<float(std::size_t)> value;
            double packed;  // the fraction of pages expected as codes
        };
        const Case cases[] = {
            {".cwa packed: 10 bits shifted, / 256",
             [&](std::size_t) { return float(counts10(rng) * 4) * (1.0f / 256.0f); }, 1.0},
            {".gt3x: / 341, rounded to 1/1000 g",
             [&](std::size_t) {
                 return float(std::round(counts12(rng) / 341.0 * 1000.0) / 1000.0);
             },
             1.0},
            {"CSV: 4 decimals parsed",
             [&](std::size_t) {
                 char text[32];
                 std::snprintf(text, sizeof text, "%.4f", std::clamp(g(rng), -3.0, 3.0));
                 return float(std::strtod(text, nullptr));
             },
             1.0},
            {".cwa AX6: 16 bits / 4096", [&](std::size_t) { return float(counts16(rng)) / 4096; },
             1.0},
            {"any float", [&](std::size_t) { return float(g(rng)); }, 0.0},
            // A NaN and 300 g fit no step: their pages (2 of 10) are kept as float32.
            {"counts with a -0, a NaN and 300 g",
             [&](std::size_t i) {
                 return i == 5000    ? -0.0f
                        : i == 9000  ? std::nanf("")
                        : i == 20000 ? 300.0f
                                     : float(counts12(rng)) / 256;
             },
             0.8},
        };
        constexpr std::size_t kN = 10 * SampleColumn::kPageSamples + 123;
        for (const Case& c : cases) {
            std::vector<float> values(kN);
            for (std::size_t i = 0; i < kN; ++i)
                values[i] = c.value(i);
            SampleColumn column;
            for (std::size_t at = 0, piece = 1; at < kN; at += piece, piece = piece * 3 + 1)
                column.append(values.data() + at, std::min(piece, kN - at));
            QCOMPARE(column.size(), kN);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < kN; ++i)
                differ += std::bit_cast<std::uint32_t>(column[i]) !=
                          std::bit_cast<std::uint32_t>(values[i]);
            std::vector<float> copied(kN - 1001);
            column.copy(1001, copied.size(), copied.data());
            for (std::size_t i = 0; i < copied.size(); ++i)
                differ += std::bit_cast<std::uint32_t>(copied[i]) !=
                          std::bit_cast<std::uint32_t>(values[1001 + i]);
            qInfo("%s: %.0f %% of pages as codes, %.2f bytes a value", c.what,
                  100 * column.packedFraction(), double(column.bytes()) / kN);
            QCOMPARE(differ, std::size_t(0));
            QCOMPARE(column.packedFraction(), c.packed);
        }
    }

    // Each real recording's samples, held in a store, are those its reader gave, bit for
    // bit; the devices' counts take 2 bytes a value.
    void realRecordingsAreHeldExactly() {
        struct Case {
            const char* file;
            double packed;  // at least this fraction of pages as codes
        };
        // GENEActiv's values are (count * 100 - offset) / gain, on no fixed step: held as
        // codes by the coding its reader declares. The GGIR CSV has 6 decimals and more
        // than 16 bits of them.
        const Case cases[] = {
            {"cwa/ax3_testfile.cwa", 1.0},
            {"cwa/ax6_testfile.cwa", 1.0},
            {"gt3x/GGIR_actigraph_testfile.gt3x", 1.0},
            {"gt3x/pygt3x_neo_v1.gt3x", 1.0},
            {"actigraph_csv/pygt3x_neo.csv", 1.0},
            {"geneactiv/GENEActiv_testfile.bin", 1.0},
            {"geneactiv/GENEAread_TESTfile.bin", 1.0},
            {"csv/GGIR_ax3_testfile_unix_timestamps.csv", 0.0},
        };
        for (const Case& c : cases) {
            ACCELCAL_SHARED_FILE(path, std::string("data/") + c.file);
            const test::Recording r = test::readAllSamples(path);
            SampleStore store;
            if (r.info.countCoding) store.declare(*r.info.countCoding);
            store.append(r.samples);
            const std::size_t n = r.samples.size();
            QCOMPARE(store.size(), n);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < n; ++i)
                differ += std::bit_cast<std::uint32_t>(store.x()[i]) !=
                              std::bit_cast<std::uint32_t>(r.samples.x[i]) ||
                          std::bit_cast<std::uint32_t>(store.y()[i]) !=
                              std::bit_cast<std::uint32_t>(r.samples.y[i]) ||
                          std::bit_cast<std::uint32_t>(store.z()[i]) !=
                              std::bit_cast<std::uint32_t>(r.samples.z[i]);
            const double packed = std::min({store.x().packedFraction(), store.y().packedFraction(),
                                            store.z().packedFraction()});
            qInfo("%s: %zu samples, %.0f %% of pages as codes, x y z in %.2f bytes a sample",
                  c.file, n, 100 * packed,
                  double(store.x().bytes() + store.y().bytes() + store.z().bytes()) / n);
            QCOMPARE(differ, std::size_t(0));
            QVERIFY2(packed >= c.packed, c.file);
            // The temperature to the nearest hundredth of a degree.
            QCOMPARE(store.hasTemperature(), !r.samples.temperatureC.empty());
            std::size_t off = 0;
            for (std::size_t i = 0; i < r.samples.temperatureC.size(); ++i)
                off += store.temperatureC(i) !=
                       static_cast<float>(std::lround(r.samples.temperatureC[i] * 100.0f)) * 0.01f;
            if (store.hasTemperature()) {
                qInfo("  temperature: %.0f %% of its pages as runs, %.3f bytes a sample",
                      100 * store.temperature().runFraction(),
                      double(store.temperature().bytes()) / n);
                // Their thermometers read once a block: every complete page as runs.
                QCOMPARE(store.temperature().runFraction(), 1.0);
            }
            QCOMPARE(off, std::size_t(0));
        }
        // Loading a .bin hands its reader's coding to the store.
        ACCELCAL_SHARED_FILE(bin, "data/geneactiv/GENEAread_TESTfile.bin");
        const auto loaded = loadRecording(bin, ReadOptions{}, FeatureOptions{});
        QCOMPARE(loaded->store.z().packedFraction(), 1.0);
    }

    // Pages of few temperature readings are kept as their runs, any other page whole:
    // every sample reads back as its hundredth of a degree, by index and replayed.
    void aTemperatureReadsBackToTheHundredth() {
        std::vector<float> t;
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
        for (int i = 0; i < 100000; ++i)  // a thermometer read every 120 samples
            t.push_back(20.0f + 0.29f * static_cast<float>((i / 120 / 700) % 9));
        for (int i = 0; i < 20000; ++i)  // one that varies from sample to sample
            t.push_back(31.5f + jitter(rng));
        t.push_back(NAN);
        t.push_back(-400.0f);
        t.push_back(400.0f);
        t.push_back(-0.004f);
        for (int i = 0; i < 5000; ++i)
            t.push_back(25.125f);
        SampleStore store;
        for (std::size_t from = 0, size = 7; from < t.size();
             from += size, size = size * 5 % 9001) {
            SampleChunk c;
            for (std::size_t i = from; i < std::min(t.size(), from + size); ++i) {
                c.timeS.push_back(i * 0.01);
                c.x.push_back(0);
                c.y.push_back(0);
                c.z.push_back(1);
                c.temperatureC.push_back(t[i]);
            }
            store.append(c);
        }
        QCOMPARE(store.size(), t.size());
        auto expected = [](float v) {  // what int16 hundredths hold
            return static_cast<float>(std::clamp(std::lround(v * 100.0f), -32768L, 32767L)) * 0.01f;
        };
        std::size_t off = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            off += std::bit_cast<std::uint32_t>(store.temperatureC(i)) !=
                   std::bit_cast<std::uint32_t>(expected(t[i]));
        QCOMPARE(off, std::size_t(0));
        QCOMPARE(store.temperatureC(100000 + 20000 + 1), -327.68f);
        const auto replay = store.reader(RecordingInfo{});
        SampleChunk c;
        std::size_t i = 0;
        while (replay->read(c))
            for (float v : c.temperatureC)
                off += std::bit_cast<std::uint32_t>(v) !=
                       std::bit_cast<std::uint32_t>(expected(t[i++]));
        QCOMPARE(i, t.size());
        QCOMPARE(off, std::size_t(0));
        const double asRuns = store.temperature().runFraction();
        qInfo("%.0f %% of the pages as runs, %zu bytes for %zu samples", 100 * asRuns,
              store.temperature().bytes(), t.size());
        QVERIFY(asRuns > 0.6 && asRuns < 0.9);  // the jittering pages kept whole
        QVERIFY(store.temperature().bytes() < t.size());
    }

    // The preview a window draws while a file is read: what a real recording's load
    // leaves in it, bucket by bucket, against the loaded store.
    void aPreviewHoldsEveryBucketsMinimumAndMaximum() {
        for (const char* file : {"cwa/ax3_testfile.cwa", "gt3x/pygt3x_neo_v1.gt3x",
                                 "geneactiv/GENEActiv_testfile.bin"}) {
            ACCELCAL_SHARED_FILE(path, std::string("data/") + file);
            LoadPreview preview;
            const auto loaded =
                loadRecording(path, ReadOptions{}, FeatureOptions{}, {}, 0, &preview);
            const LoadPreview::Snapshot p = preview.snapshot();
            qInfo("%s: %zu buckets of %zu samples", file, p.timeS.size(), p.bucketSamples);
            QVERIFY2(checkPreview(p, loaded->store) > 0, file);
            QCOMPARE(p.firstS, loaded->store.time().at(0));
            QCOMPARE(p.expectedEndS, loaded->store.time().at(loaded->store.size() - 1));
        }
        // A recording of unknown length (gzip), in uneven chunks, with a NaN and a spike:
        // the buckets grow two by two and never pass twice the number wanted.
        SampleStore store;
        LoadPreview preview;
        preview.begin(0, 100);
        std::mt19937 rng(2);
        std::normal_distribution<float> noise(0, 0.01f);
        std::size_t i = 0;
        SampleChunk all;
        for (std::size_t size = 1; i < 1500000; size = size * 3 % 70001 + 1) {
            SampleChunk c;
            for (std::size_t k = 0; k < size; ++k, ++i) {
                c.timeS.push_back(i * 0.01);
                c.x.push_back(i == 777777 ? NAN : noise(rng));
                c.y.push_back(i == 1234567 ? -7.5f : noise(rng));
                c.z.push_back(1 + noise(rng));
            }
            store.append(c);
            preview.add(c, 0.5);
            all.timeS.insert(all.timeS.end(), c.timeS.begin(), c.timeS.end());
            all.x.insert(all.x.end(), c.x.begin(), c.x.end());
            all.y.insert(all.y.end(), c.y.begin(), c.y.end());
            all.z.insert(all.z.end(), c.z.begin(), c.z.end());
            QVERIFY(preview.snapshot().timeS.size() < 2 * LoadPreview::kBuckets);
        }
        const LoadPreview::Snapshot during = preview.snapshot();
        QVERIFY(during.expectedEndS > store.time().at(store.size() - 1) * 1.9);  // half read
        preview.finish();
        const LoadPreview::Snapshot p = preview.snapshot();
        QCOMPARE(p.bucketSamples, std::size_t(512));
        QCOMPARE(checkPreview(p, store), (store.size() + 511) / 512);
        QCOMPARE(*std::min_element(p.lo[kY].begin(), p.lo[kY].end()), -7.5f);
        // Known in advance: about kBuckets buckets, none merged.
        LoadPreview known;
        known.begin(store.size(), 100);
        known.add(all, 1);
        known.finish();
        const std::size_t bucket = (store.size() + 2047) / 2048;
        QCOMPARE(known.snapshot().bucketSamples, bucket);
        QCOMPARE(checkPreview(known.snapshot(), store), (store.size() + bucket - 1) / bucket);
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
