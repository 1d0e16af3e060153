// SPDX-License-Identifier: GPL-3.0-or-later
// The GGIR golden cases (../shared/reference/ggir): our ggir method must reproduce
// GGIR's own fit, converged must reach what GGIR's update reaches when run to the end
// and recover the truth, and case c must be refused.
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "accelcal/calibration.h"
#include "accelcal/features.h"
#include "accelcal/simulate.h"
#include "accelcal/stillness.h"
#include "test_support.h"

using namespace accelcal;

namespace {

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

double round5(double g) {
    return std::round(g * 1e5) / 1e5;
}

// Fails when any axis is further than tolerance; prints how close it came.
void compareTriple(const std::array<double, 3>& got, const nlohmann::json& want, double tolerance,
                   const char* what) {
    double worst = 0;
    for (int a = 0; a < 3; ++a)
        worst = std::max(worst, std::fabs(got[a] - want.at(a).get<double>()));
    qInfo("%s: largest difference %.3g (tolerance %.3g)", what, worst, tolerance);
    for (int a = 0; a < 3; ++a) {
        const double w = want.at(a).get<double>();
        if (std::fabs(got[a] - w) > tolerance)
            QFAIL(qPrintable(QString("%1[%2]: got %3, GGIR %4 (tolerance %5)")
                                 .arg(what)
                                 .arg(a)
                                 .arg(got[a], 0, 'g', 12)
                                 .arg(w, 0, 'g', 12)
                                 .arg(tolerance)));
    }
}

CalibrationResult fitCase(const std::string& csv, FitMethod method, double hours) {
    StillPoints points = test::readGgirStillWindows(csv);
    points.completeHours = hours;
    CalibrationOptions options;
    options.method = method;
    return calibrate(points, options);
}

// Samples held in memory, served as a recording.
struct MemoryRecording : SampleReader {
    explicit MemoryRecording(double rateHz) {
        info_.nominalRateHz = rateHz;
        info_.format = "memory";
    }
    void add(double t, std::array<float, 3> v) {
        timeS.push_back(t);
        xyz.push_back(v);
    }
    const RecordingInfo& info() const override { return info_; }
    double fractionRead() const override {
        return timeS.empty() ? 1 : double(next_) / double(timeS.size());
    }
    bool read(SampleChunk& c) override {
        c.clear();
        for (std::size_t k = 0; k < 65536 && next_ < timeS.size(); ++k, ++next_) {
            c.timeS.push_back(timeS[next_]);
            c.x.push_back(xyz[next_][0]);
            c.y.push_back(xyz[next_][1]);
            c.z.push_back(xyz[next_][2]);
        }
        return !c.empty();
    }
    std::vector<double> timeS;
    std::vector<std::array<float, 3>> xyz;

private:
    RecordingInfo info_;
    std::size_t next_ = 0;
};

// GGIR's g.calibrate reading, written from its documented rules, on raw samples: it
// uses floor(N / (3600 sf)) * 3600 sf samples (whole hours; a last part-hour is never
// read), cuts them into windows of 10 sf samples, drops the first window, and keeps
// those with every SD below 13 mg and every |mean| below 2 g. The means, in order.
std::vector<Vec3> ggirStillMeans(const std::vector<std::array<float, 3>>& samples, double sf) {
    const std::size_t perHour = static_cast<std::size_t>(3600 * sf),
                      perWindow = static_cast<std::size_t>(10 * sf);
    const std::size_t used = samples.size() / perHour * perHour;
    std::vector<Vec3> means;
    for (std::size_t w = 1; w < used / perWindow; ++w) {  // from 1: the first window is dropped
        Vec3 mean{}, sd{};
        for (int a = 0; a < 3; ++a) {
            double sum = 0, sumSq = 0;
            for (std::size_t i = w * perWindow; i < (w + 1) * perWindow; ++i)
                sum += samples[i][a];
            mean[a] = sum / static_cast<double>(perWindow);
            for (std::size_t i = w * perWindow; i < (w + 1) * perWindow; ++i)
                sumSq += (samples[i][a] - mean[a]) * (samples[i][a] - mean[a]);
            sd[a] = std::sqrt(sumSq / static_cast<double>(perWindow - 1));
        }
        bool still = true;
        for (int a = 0; a < 3; ++a)
            still = still && sd[a] < 0.013 && std::fabs(mean[a]) < 2;
        if (still) means.push_back(mean);
    }
    return means;
}

}  // namespace

class GgirGoldenTest : public QObject {
    Q_OBJECT
private slots:
    void ggirMethodReproducesGgir() {
        ACCELCAL_SHARED_FILE(csv, "reference/ggir/b_still_windows.csv");
        ACCELCAL_SHARED_FILE(expected, "reference/ggir/b_expected.json");
        const auto g = readJson(expected).at("ggir");
        const CalibrationResult r = fitCase(csv, FitMethod::Ggir, 26);
        QVERIFY(r.fitted);
        QCOMPARE(r.stillWindows, g.at("npoints").get<std::size_t>());
        QCOMPARE(r.iterations, g.at("iterations").get<int>());
        QVERIFY(r.temperatureUsed);
        QVERIFY(std::fabs(r.coefficients.referenceTemperatureC -
                          g.at("meantempcal").get<double>()) < 1e-9);
        compareTriple(r.coefficients.offsetG, g.at("offset"), 1e-6, "offset");
        compareTriple(r.coefficients.scale, g.at("scale"), 1e-6, "scale");
        compareTriple(r.coefficients.temperatureCoefficientGPerC, g.at("tempoffset"), 1e-6,
                      "tempoffset");
        QCOMPARE(round5(r.errorBeforeMg / 1000), g.at("cal.error.start").get<double>());
        QCOMPARE(round5(r.errorAfterMg / 1000), g.at("cal.error.end").get<double>());
        QVERIFY(r.accepted);
    }

    // --ggir-windows chooses the windows GGIR's reading chooses, on a recording whose
    // last 24 minutes are a part-hour and whose first window is still.
    void ggirWindowsAreTheOnesGgirReads() {
        SimulationOptions o;
        o.days = 26.4 / 24;
        o.rateHz = 25;
        o.seed = 2;
        // A still minute (flat on a table), then the simulated wearer: the first window
        // is still, so GGIR's drop of it shows.
        MemoryRecording samples(o.rateHz);
        for (int i = 0; i < 60 * 25; ++i)
            samples.add(o.startS - 60 + i / o.rateHz,
                        {0.012f + 0.003f * float(i % 7 - 3) / 3, -0.02f, -1.01f});
        SimulatedRecording simulated(o);
        for (SampleChunk chunk; simulated.read(chunk);)
            for (std::size_t i = 0; i < chunk.size(); ++i)
                samples.add(chunk.timeS[i], {chunk.x[i], chunk.y[i], chunk.z[i]});
        const std::vector<Vec3> ggir = ggirStillMeans(samples.xyz, o.rateHz);
        const FeatureSet features = extractFeatures(samples, {});
        StillnessOptions ours;
        const StillSelection all = selectStill(features, ours);
        QVERIFY(!all.windows.empty() && all.windows.front() == 0);
        QVERIFY(features.windows[all.windows.back()].startS >
                features.timeline.firstS + 26 * 3600);  // the part-hour
        ours.ggirWindows = true;
        const StillSelection likeGgir = selectStill(features, ours);
        QCOMPARE(likeGgir.windows.size(), ggir.size());
        QVERIFY(likeGgir.windows.front() != 0);
        QCOMPARE(likeGgir.unreadWindows, std::size_t(25 * 6));  // 26 h 25 min recorded, 26 h read
        double worst = 0;
        for (std::size_t k = 0; k < ggir.size(); ++k)
            for (int a = 0; a < 3; ++a)
                worst = std::max(
                    worst, std::fabs(features.windows[likeGgir.windows[k]].meanG[a] - ggir[k][a]));
        qInfo("%zu still windows as GGIR reads them; largest difference of a mean %.3g g",
              ggir.size(), worst);
        QVERIFY(worst < 1e-9);
    }

    void convergedMatchesGgirRunToConvergenceAndTruth() {
        ACCELCAL_SHARED_FILE(csv, "reference/ggir/b_still_windows.csv");
        ACCELCAL_SHARED_FILE(expected, "reference/ggir/b_expected.json");
        ACCELCAL_SHARED_FILE(truthFile, "reference/ggir/b_truth.json");
        const auto g = readJson(expected).at("ggir_run_to_convergence");
        const CalibrationResult r = fitCase(csv, FitMethod::Converged, 26);
        QVERIFY(r.accepted);
        compareTriple(r.coefficients.offsetG, g.at("offset"), 1e-5, "offset");
        compareTriple(r.coefficients.scale, g.at("scale"), 1e-5, "scale");
        compareTriple(r.coefficients.temperatureCoefficientGPerC, g.at("tempoffset"), 1e-5,
                      "tempoffset");
        QCOMPARE(round5(r.errorAfterMg / 1000), g.at("cal.error.end").get<double>());

        // The truth, in GGIR's form (b_truth.json's note): tempcoef is 0 here, so the
        // offset and scale are the truth's own.
        const auto t = readJson(truthFile);
        compareTriple(r.coefficients.offsetG, t.at("offset"), 2e-5, "truth offset");
        compareTriple(r.coefficients.scale, t.at("scale"), 2e-5, "truth scale");
        compareTriple(r.coefficients.temperatureCoefficientGPerC, t.at("tempcoef"), 5e-6,
                      "truth tempcoef");
    }

    void robustRecoversTruth() {
        ACCELCAL_SHARED_FILE(csv, "reference/ggir/b_still_windows.csv");
        ACCELCAL_SHARED_FILE(truthFile, "reference/ggir/b_truth.json");
        const CalibrationResult r = fitCase(csv, FitMethod::Robust, 26);
        QVERIFY(r.accepted);
        const auto t = readJson(truthFile);
        compareTriple(r.coefficients.offsetG, t.at("offset"), 5e-5, "truth offset");
        compareTriple(r.coefficients.scale, t.at("scale"), 5e-5, "truth scale");
        compareTriple(r.coefficients.temperatureCoefficientGPerC, t.at("tempcoef"), 1e-5,
                      "truth tempcoef");
        QVERIFY(r.standardError.has_value());
        for (int a = 0; a < 3; ++a) {
            // The truth lies within a few standard errors of the estimate.
            const double se = r.standardError->offsetG[a];
            QVERIFY2(se > 0 && se < 1e-3, qPrintable(QString::number(se)));
        }
    }

    void sphereNotPopulatedIsRefused_data() {
        QTest::addColumn<int>("method");
        QTest::newRow("ggir") << int(FitMethod::Ggir);
        QTest::newRow("converged") << int(FitMethod::Converged);
        QTest::newRow("robust") << int(FitMethod::Robust);
    }
    void sphereNotPopulatedIsRefused() {
        QFETCH(int, method);
        ACCELCAL_SHARED_FILE(csv, "reference/ggir/c_still_windows.csv");
        ACCELCAL_SHARED_FILE(expected, "reference/ggir/c_expected.json");
        const auto g = readJson(expected).at("ggir");
        const CalibrationResult r = fitCase(csv, FitMethod(method), 100);
        QVERIFY(!r.fitted);
        QVERIFY(!r.accepted);
        QVERIFY(r.applied().isIdentity());
        QVERIFY(!r.gates.populated);
        QCOMPARE(r.stillWindows, g.at("npoints").get<std::size_t>());
        QCOMPARE(round5(r.errorBeforeMg / 1000), g.at("cal.error.start").get<double>());
        QVERIFY(hasFinding(r.findings, finding::kSphereNotCovered));
        bool named = false;
        for (const Finding& f : r.findings)
            named =
                named || f.sentence.find("no still data with z below -0.3 g") != std::string::npos;
        QVERIFY2(named, "the QC names the missing side of the sphere");
    }
};

QTEST_APPLESS_MAIN(GgirGoldenTest)
#include "test_ggir_golden.moc"
