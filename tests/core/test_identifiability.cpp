// SPDX-License-Identifier: GPL-3.0-or-later
// A calibration is accepted only when the still windows determine it. Judged against a
// known truth over the whole sphere (every direction of gravity, the recording's
// temperatures), not on the postures the fit was bent to: the degenerate layouts that
// fooled the fits are refused with their own reasons; full coverage is accepted with a
// bound that covers its true error; a seeded part of the simulation study
// (tests/support/posture_study.h; the whole table: accelcal-bench-identifiability)
// never accepts a fit that makes the sphere worse, and its bounds cover the truth.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "accelcal/calibration.h"
#include "accelcal/identifiability.h"
#include "accelcal/pipeline.h"
#include "accelcal/simulate.h"
#include "posture_study.h"

using namespace accelcal;
using namespace accelcal::test;

namespace {

constexpr FitMethod kMethods[] = {FitMethod::Robust, FitMethod::Converged, FitMethod::Ggir};

QString codesOf(const CalibrationResult& r) {
    QString s;
    for (const Finding& f : r.findings)
        s += QString::fromStdString(f.code) + " ";
    return s;
}

PostureCase layoutCase(PostureLayout layout, int postures, std::uint64_t seed) {
    PostureCase c;
    c.seed = seed;
    c.layout = layout;
    c.postures = postures;
    c.maxWindowsPerPosture = 120;
    c.noiseMg = 5;
    c.sharedErrorMg = 1;
    return c;
}

}  // namespace

class IdentifiabilityTest : public QObject {
    Q_OBJECT

private slots:
    // The cases: five postures that pass the sphere gate, the eight corners of a
    // cube. Before, the fits bent to them were accepted with the whole sphere worse.
    void fewPosturesAreRefusedAsTooFew() {
        for (std::uint64_t seed = 1; seed <= 8; ++seed)
            for (FitMethod m : kMethods) {
                const PostureRecording rec =
                    simulatePostures(layoutCase(PostureLayout::FewCoveringTheSphere, 5, seed));
                CalibrationOptions o;
                o.method = m;
                const CalibrationResult r = calibrate(rec.points, o);
                QVERIFY2(r.gates.passed(),
                         "the layout passes the sphere gate: only the new rules can refuse it");
                QVERIFY2(!r.accepted, qPrintable(codesOf(r)));
                QVERIFY(r.applied().isIdentity());
                QCOMPARE(r.findings.front().code, std::string(finding::kRefused));
                QVERIFY2(hasFinding(r.findings, finding::kTooFewOrientations),
                         qPrintable(codesOf(r)));
                QVERIFY(r.distinctOrientations <= 5);  // two may lie within 15° of each other
            }
    }

    void theCubesCornersDoNotDetermineTheGains() {
        // Every corner sees each axis at ±0.577 g: only the sum of the squared gains
        // shows. Refits without one corner cannot reveal it (they all keep the gains
        // where they started); the jackknife's linearised solve sees the singularity.
        // (Held in a jig: where the windows wander a few degrees around each corner,
        // the gains are weakly determined, and the bound says how weakly.)
        double worstMg = 0;
        for (std::uint64_t seed = 1; seed <= 4; ++seed)
            for (FitMethod m : kMethods) {
                PostureCase c = layoutCase(PostureLayout::CubeCorners, 8, seed);
                c.wanderDeg = 0.2;
                const PostureRecording rec = simulatePostures(c);
                CalibrationOptions o;
                o.method = m;
                const CalibrationResult r = calibrate(rec.points, o);
                QCOMPARE(r.distinctOrientations, std::size_t(8));
                QVERIFY2(!r.accepted,
                         qPrintable(codesOf(r) + QString::number(r.calibrationUncertaintyMg)));
                QVERIFY2(hasFinding(r.findings, finding::kUncertaintyTooHigh) ||
                             hasFinding(r.findings, finding::kUndetermined),
                         qPrintable(codesOf(r)));
                worstMg = std::max(worstMg, wholeSphereError(r.coefficients, rec).maxMg);
            }
        qInfo("the cube's corners: fits up to %.1f mg off somewhere on the sphere", worstMg);
        QVERIFY(worstMg > 3 * CalibrationOptions{}.identifiability.maxUncertaintyMg);
    }

    void orientationsNearAPlaneOrALineAreRefused() {
        const PostureRecording plane =
            simulatePostures(layoutCase(PostureLayout::NearAPlane, 25, 3));
        const CalibrationResult r = calibrate(plane.points);
        QVERIFY2(!r.accepted && hasFinding(r.findings, finding::kOrientationsOnAPlane),
                 qPrintable(codesOf(r)));
        QVERIFY(r.orientationSpread[0] < 0.02 && r.orientationSpread[1] > 0.3);
        // Gravity along one axis only, with the sphere gate opened so the fit runs.
        PostureRecording line = simulatePostures(layoutCase(PostureLayout::Random, 12, 4));
        for (Vec3& m : line.points.meanG) {
            const double side = m[2] >= 0 ? 1 : -1;
            m = {0.01 * m[0], 0.01 * m[1],
                 side * std::sqrt(1 - 1e-4 * (m[0] * m[0] + m[1] * m[1]))};
        }
        CalibrationOptions open;
        open.gates.sphereCriterionG = -10;
        open.identifiability.minOrientations = 1;
        const CalibrationResult l = calibrate(line.points, open);
        QVERIFY2(!l.accepted && hasFinding(l.findings, finding::kOrientationsOnALine),
                 qPrintable(codesOf(l)));
    }

    void fullCoverageIsAcceptedWithABoundThatCoversItsTrueError() {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            PostureCase c = layoutCase(PostureLayout::Random, 40, seed);
            c.maxWindowsPerPosture = 200;
            c.sharedErrorMg = 0.2;
            c.noiseMg = 4;
            const PostureRecording rec = simulatePostures(c);
            const CalibrationResult r = calibrate(rec.points);
            QVERIFY2(r.accepted,
                     qPrintable(codesOf(r) + QString::number(r.calibrationUncertaintyMg)));
            QCOMPARE(r.findings.front().code, std::string(finding::kCalibrated));
            const double truth = wholeSphereError(r.coefficients, rec).maxMg;
            qInfo("seed %llu: %zu orientations, bound %.2f mg, true worst-direction error %.2f mg",
                  static_cast<unsigned long long>(seed), r.distinctOrientations,
                  r.calibrationUncertaintyMg, truth);
            QVERIFY(r.distinctOrientations >= 30);
            QVERIFY(truth <= r.calibrationUncertaintyMg);
            QVERIFY(r.calibrationUncertaintyMg < 2);
        }
    }

    void aSimulatedRecordingOfDaysIsAcceptedAndItsBoundCoversTheTruth() {
        SimulationOptions o;
        o.days = 2;
        o.rateHz = 10;
        o.seed = 21;
        SimulatedRecording source(o);
        const FileCalibration f = calibrateReader(source, {});
        const CalibrationResult& r = f.result;
        QVERIFY2(r.accepted, qPrintable(codesOf(r)));
        // The truth's correction against the fit's, over the temperatures it saw.
        const StillPoints p = gatherStillPoints(f.features, f.still);
        const double truthMg = correctionDistanceMg(r.coefficients, o.truth, p.temperatureSpanC);
        qInfo("two days: %zu orientations, bound %.2f mg, true worst-direction error %.2f mg",
              r.distinctOrientations, r.calibrationUncertaintyMg, truthMg);
        QVERIFY(truthMg <= r.calibrationUncertaintyMg);
        QVERIFY(r.calibrationUncertaintyMg < 1);
    }

    // The seeded part of the study: every method, random layouts of 2-40 postures.
    void theStudyNeverAcceptsAFitThatMakesTheSphereWorse() {
        constexpr int kCases = 120;
        for (FitMethod m : kMethods) {
            int fitted = 0, accepted = 0, bounded = 0, covered = 0;
            double worstAcceptedMg = 0;
            for (int k = 1; k <= kCases; ++k) {
                const StudyOutcome s = runPostureCase(randomPostureCase(k), m);
                fitted += s.fitted;
                accepted += s.accepted;
                if (s.accepted) {
                    QVERIFY2(
                        !s.worse(),
                        qPrintable(
                            QString("case %1 (%2) accepted and worse").arg(k).arg(methodName(m))));
                    worstAcceptedMg = std::max(worstAcceptedMg, s.after.maxMg);
                }
                if (s.fitted && std::isfinite(s.boundMg)) {
                    ++bounded;
                    covered += s.covered();
                }
            }
            qInfo(
                "%s: %d of %d fitted, %d accepted, worst accepted %.1f mg; the bound covered %d of "
                "%d",
                methodName(m), fitted, kCases, accepted, worstAcceptedMg, covered, bounded);
            QVERIFY(accepted > 5);
            QVERIFY(worstAcceptedMg <= 1.5 * CalibrationOptions{}.identifiability.maxUncertaintyMg);
            QVERIFY(covered >= 0.9 * bounded);
        }
    }

    // The same cases without the rules: fits far off on the sphere were accepted. (If
    // this stops failing the old way, the study no longer tests what the rules are for.)
    void withoutTheRulesTheStudyAcceptsFitsFarOff() {
        CalibrationOptions before;
        before.identifiability.minOrientations = 0;
        before.identifiability.minSpreadEigenvalue = 0;
        before.identifiability.maxUncertaintyMg = INFINITY;
        double worst = 0;
        for (int k = 1; k <= 120; ++k) {
            const StudyOutcome s =
                runPostureCase(randomPostureCase(k), FitMethod::Converged, before);
            if (s.accepted) worst = std::max(worst, s.after.maxMg);
        }
        qInfo(
            "without the rules, the converged fit accepted one %.1f mg off somewhere on the sphere",
            worst);
        QVERIFY(worst > 20);
    }

    // Windows of one posture are not independent: taken as independent, the bound covers
    // the truth far less often than 95 %; the jackknife over orientations does not.
    void windowsOfOnePostureAreNotIndependent() {
        int fits = 0, coveredNaive = 0, coveredClusters = 0;
        for (int k = 1; k <= 60; ++k) {
            const PostureRecording rec = simulatePostures(randomPostureCase(k));
            const CalibrationResult r = calibrate(rec.points);
            if (!r.fitted || !std::isfinite(r.calibrationUncertaintyMg)) continue;
            ++fits;
            const double truth = wholeSphereError(r.coefficients, rec).maxMg;
            const std::vector<double> ones(rec.points.size(), 1.0);
            const double naive = calibrationUncertainty(rec.points, ones, r.coefficients,
                                                        clusterOrientations(rec.points.meanG, 0))
                                     .boundMg;
            coveredNaive += truth <= naive;
            coveredClusters += truth <= r.calibrationUncertaintyMg;
        }
        qInfo(
            "of %d fits, the bound covered the truth: windows independent %d, orientation clusters "
            "%d",
            fits, coveredNaive, coveredClusters);
        QVERIFY(fits > 20);
        QVERIFY(coveredNaive < 0.6 * fits);
        QVERIFY(coveredClusters >= 0.9 * fits);
    }

    void clustersFollowOrientationNotTime() {
        // Two postures visited twice, and one window between them.
        const std::vector<Vec3> m = {{0, 0, 1},       {0.01, 0, 1},   {1, 0, 0},
                                     {0, 0.02, 0.99}, {0.99, 0.1, 0}, {0, 1, 0}};
        const OrientationClusters c = clusterOrientations(m, 15);
        QCOMPARE(c.count(), std::size_t(3));
        QCOMPARE(c.clusterOf, (std::vector<std::uint32_t>{0, 0, 1, 0, 1, 2}));
        QCOMPARE(c.size, (std::vector<std::uint32_t>{3, 2, 1}));
        QVERIFY(std::fabs(c.spread[0] + c.spread[1] + c.spread[2] - 1) < 1e-12);
    }

    void theNormStatisticsOfTheSeedWriteUp() {
        StillPoints p;
        p.meanG = {{0, 0, 1.01}, {0, 0.99, 0}, {-1.02, 0, 0}};
        const NormStatistics s = normStatistics(p, Coefficients{});
        QVERIFY(std::fabs(s.meanG - 1.00666666666667) < 1e-12);
        QVERIFY(std::fabs(s.sdMg - 15.2752523165195) < 1e-9);
    }

    // Every code the program can give is in the documented list, in the same order.
    void everyFindingCodeIsDocumented() {
        std::ifstream in(ACCELCAL_SOURCE_DIR "/docs/method.md");
        QVERIFY(in.good());
        std::stringstream text;
        text << in.rdbuf();
        const std::string doc = text.str();
        std::size_t at = 0;
        for (std::string_view code : kAllFindingCodes) {
            const std::size_t found = doc.find("| `" + std::string(code) + "` |", at);
            QVERIFY2(found != std::string::npos, std::string(code).c_str());
            at = found;
        }
    }
};

QTEST_APPLESS_MAIN(IdentifiabilityTest)
#include "test_identifiability.moc"
