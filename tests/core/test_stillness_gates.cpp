// SPDX-License-Identifier: GPL-3.0-or-later
// Still-window selection and the gates, on hand-made windows.
#include <QtTest>

#include "accelcal/gates.h"
#include "accelcal/stillness.h"

using namespace accelcal;

namespace {
Window window(Vec3 mean, Vec3 sd, double temperature = 25) {
    Window w;
    w.meanG = mean;
    w.sdG = sd;
    w.complete = true;
    w.samples = 250;
    w.meanTemperatureC = temperature;
    return w;
}
}  // namespace

class StillnessGatesTest : public QObject {
    Q_OBJECT
private slots:
    void thresholdsAreStrict() {
        StillnessOptions o;
        QVERIFY(isStill(window({0, 0, 1}, {0.012, 0.012, 0.012}), o));
        QVERIFY(!isStill(window({0, 0, 1}, {0.013, 0.001, 0.001}), o));    // strictly below 13 mg
        QVERIFY(!isStill(window({0, 0, 2.0}, {0.001, 0.001, 0.001}), o));  // |mean| < 2 g
        Window incomplete = window({0, 0, 1}, {0.001, 0.001, 0.001});
        incomplete.complete = false;
        QVERIFY(!isStill(incomplete, o));
        o.minSdG = 0.002;
        QVERIFY(!isStill(window({0, 0, 1}, {0.001, 0.005, 0.005}), o));
        QVERIFY(isStill(window({0, 0, 1}, {0.002, 0.005, 0.005}), o));
    }

    void repeatedWindowsAreDropped() {
        FeatureSet f;
        // A stuck sensor repeats a window; a device's fill is flat (SD 0 on all axes).
        f.windows = {window({0, 0, 1}, {0.003, 0.003, 0.003}),
                     window({0.5, 0, 0.8}, {0.002, 0.001, 0.002}),
                     window({0.5, 0, 0.8}, {0.002, 0.001, 0.002}),
                     window({0.5, 0, 0.8}, {0.002, 0.001, 0.002}),
                     window({0, 1, 0}, {0.2, 0.2, 0.2}),
                     window({0.6, 0, 0.8}, {0, 0, 0}),
                     window({0, 0, -1}, {0, 0.001, 0})};
        StillSelection s = selectStill(f, StillnessOptions{});
        QCOMPARE(s.windows, (std::vector<std::uint32_t>{0, 1, 6}));
        QCOMPARE(s.repeatedDropped, std::size_t(3));
        // As GGIR counts for its minimum of data: the fill is not data.
        QCOMPARE(s.completeWindows, std::size_t(4));
        StillnessOptions keep;
        keep.dropRepeated = false;
        QCOMPARE(selectStill(f, keep).windows.size(), std::size_t(6));
    }

    void gatherCarriesTemperatures() {
        FeatureSet f;
        f.hasTemperature = true;
        f.windowS = 10;
        f.windows = {window({0, 0, 1}, {0.003, 0.003, 0.003}, 21),
                     window({0, 1, 0}, {0.003, 0.003, 0.003}, 22)};
        const StillPoints p = gatherStillPoints(f, selectStill(f, StillnessOptions{}));
        QCOMPARE(p.size(), std::size_t(2));
        QCOMPARE(p.temperatureC[1], 22.0);
        QCOMPARE(p.completeHours, 20 / 3600.0);
    }

    void sphereCoverageNamesWhatIsMissing() {
        const auto axes = sphereCoverage({{0.9, 0.1, -0.4}, {-0.5, 0.2, 0.8}, {0, 0.35, 0}}, 0.3);
        QVERIFY(axes[0].covered());
        QVERIFY(axes[1].above && !axes[1].below);
        QVERIFY(axes[2].covered());
        const auto missing = describeMissingCoverage(axes, 0.3);
        QCOMPARE(missing.size(), std::size_t(1));
        QCOMPARE(missing[0], std::string("no still data with y below -0.3 g"));
    }

    void gatesPassAndFail() {
        StillPoints p;
        p.completeHours = 48;
        for (int i = 0; i < 60; ++i) {
            const int face = i % 6;
            Vec3 m{0, 0, 0};
            m[face / 2] = face % 2 ? -1.0 : 1.0;
            p.meanG.push_back(m);
        }
        GateReport r = checkGates(p, GateOptions{});
        QVERIFY(r.passed());
        QVERIFY(r.problems.empty());
        QVERIFY(r.warnings.empty());

        StillPoints few = p;
        few.meanG.resize(12);
        r = checkGates(few, GateOptions{});
        QVERIFY(r.passed());
        QCOMPARE(r.warnings.size(), std::size_t(1));  // fewer than 50

        few.meanG.resize(6);
        r = checkGates(few, GateOptions{});
        QVERIFY(!r.enoughStill);
        QVERIFY(!r.passed());

        StillPoints shortRecording = p;
        shortRecording.completeHours = 0.2;
        r = checkGates(shortRecording, GateOptions{});
        QVERIFY(!r.enoughData);
        QCOMPARE(r.problems.front().code, std::string(finding::kTooShort));
    }
};

QTEST_APPLESS_MAIN(StillnessGatesTest)
#include "test_stillness_gates.moc"
