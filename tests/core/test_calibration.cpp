// SPDX-License-Identifier: GPL-3.0-or-later
// Fits on simulated recordings with a known truth, the refusals, and the trap.
#include <ceres/ceres.h>

#include <QtTest>

#include <cmath>

#include "../../core/src/fit/fits.h"
#include "accelcal/calibration.h"
#include "accelcal/error.h"
#include "accelcal/features.h"
#include "accelcal/pipeline.h"
#include "accelcal/simulate.h"
#include "test_support.h"

using namespace accelcal;

namespace {

FeatureSet simulatedFeatures(const SimulationOptions& o) {
    SimulatedRecording rec(o);
    return extractFeatures(rec, FeatureOptions{});
}

StillPoints stillPoints(const FeatureSet& f) {
    return gatherStillPoints(f, selectStill(f, StillnessOptions{}));
}

bool mentions(const CalibrationResult& r, const char* text) {
    for (const Finding& f : r.findings)
        if (f.sentence.find(text) != std::string::npos) return true;
    return false;
}

QString qcText(const CalibrationResult& r) {
    QString s;
    for (const Finding& f : r.findings)
        s += QString::fromStdString(f.code + ": " + f.sentence) + " | ";
    return s;
}

// A still sensor in one orientation for the given hours, or in motion all along.
class SyntheticSource : public SampleReader {
public:
    SyntheticSource(double hours, double rateHz, bool moving)
        : total_(static_cast<std::size_t>(hours * 3600 * rateHz)),
          rate_(rateHz),
          moving_(moving),
          noise_(7) {
        info_.nominalRateHz = rateHz;
        info_.format = "synthetic";
    }
    const RecordingInfo& info() const override { return info_; }
    double fractionRead() const override { return double(next_) / double(total_); }
    bool read(SampleChunk& c) override {
        c.clear();
        for (std::size_t k = 0; k < 10000 && next_ < total_; ++k, ++next_) {
            const double t = double(next_) / rate_;
            const double swing = moving_ ? 0.4 * std::sin(2 * M_PI * 1.8 * t) : 0.0;
            c.timeS.push_back(t);
            c.x.push_back(float(0.05 + swing + 0.004 * gauss()));
            c.y.push_back(float(-0.02 + 0.004 * gauss()));
            c.z.push_back(float(-1.01 + 0.004 * gauss()));
        }
        return !c.empty();
    }

private:
    double gauss() {  // cheap, deterministic noise
        noise_ = noise_ * 6364136223846793005ull + 1442695040888963407ull;
        double s = 0;
        for (int i = 0; i < 4; ++i)
            s += double((noise_ >> (16 * i)) & 0xffff) / 65535.0;
        return (s - 2) * std::sqrt(3.0);
    }
    RecordingInfo info_;
    std::size_t total_, next_ = 0;
    double rate_;
    bool moving_;
    std::uint64_t noise_;
};

// The robust fit as Ceres' documentation writes it: one residual block per still point
// under ceres::HuberLoss, derivatives by Ceres' autodiff, the same bounds and tolerances.
// accelcal hands Ceres groups of points instead (fit/robust_fit.cpp); this is what they
// must agree with.
struct PointDistance {
    Vec3 meanG;
    double centredC;
    template <typename T>
    bool operator()(const T* offset, const T* scale, const T* slope, T* r) const {
        T norm2(0);
        for (int a = 0; a < 3; ++a) {
            const T v = (T(meanG[a]) + offset[a]) * scale[a] + T(centredC) * slope[a];
            norm2 += v * v;
        }
        r[0] = sqrt(norm2) - T(1);
        return true;
    }
};

void addTextbookResiduals(ceres::Problem& problem, const StillPoints& p, double referenceC,
                          ceres::LossFunction* loss, double* offset, double* scale, double* slope) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double centredC = p.hasTemperature() ? p.temperatureC[i] - referenceC : 0.0;
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointDistance, 1, 3, 3, 3>(
                                     new PointDistance{p.meanG[i], centredC}),
                                 loss, offset, scale, slope);
    }
}

ceres::Problem::Options sharedLoss() {
    ceres::Problem::Options o;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
}

Coefficients textbookRobustFit(const StillPoints& p, double referenceC,
                               const CalibrationOptions& o) {
    Coefficients c;
    double* offset = c.offsetG.data();
    double* scale = c.scale.data();
    double* slope = c.temperatureCoefficientGPerC.data();
    ceres::Problem problem(sharedLoss());
    ceres::HuberLoss loss(o.robustLossScaleG);
    addTextbookResiduals(problem, p, referenceC, &loss, offset, scale, slope);
    for (int a = 0; a < 3; ++a) {
        problem.SetParameterLowerBound(scale, a, 1 - o.robustScaleBound);
        problem.SetParameterUpperBound(scale, a, 1 + o.robustScaleBound);
        problem.SetParameterLowerBound(offset, a, -1.0);
        problem.SetParameterUpperBound(offset, a, 1.0);
    }
    if (!p.hasTemperature()) problem.SetParameterBlockConstant(slope);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = o.maxIterations;
    solver.function_tolerance = 1e-14;
    solver.parameter_tolerance = 1e-12;
    solver.gradient_tolerance = 1e-16;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (!summary.IsSolutionUsable()) throw std::runtime_error(summary.BriefReport());
    return c;
}

// What Levenberg-Marquardt sees of a problem at its parameters: the cost, the gradient
// J^T r and J^T J (with the loss applied, as the solver applies it).
struct LocalModel {
    double cost = 0;
    Eigen::VectorXd gradient;
    Eigen::MatrixXd jtj;
};

LocalModel localModel(ceres::Problem& problem) {
    LocalModel m;
    std::vector<double> gradient;
    ceres::CRSMatrix crs;
    problem.Evaluate(ceres::Problem::EvaluateOptions{}, &m.cost, nullptr, &gradient, &crs);
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int r = 0; r < crs.num_rows; ++r)
        for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k)
            j(r, crs.cols[k]) = crs.values[k];
    m.gradient = Eigen::Map<Eigen::VectorXd>(gradient.data(), Eigen::Index(gradient.size()));
    m.jtj = j.transpose() * j;
    return m;
}

// A fifth of the points pushed 50 mg off the sphere, beyond the Huber loss' 5 mg.
void pushOutliers(StillPoints& p) {
    for (std::size_t i = 0; i < p.size(); i += 5)
        for (double& g : p.meanG[i])
            g *= 1.05;
}

// Every k-th of the points, so that they still cover the sphere.
void thinTo(StillPoints& p, std::size_t n) {
    if (p.size() < n) throw std::logic_error("fewer still points than the case needs");
    const std::size_t step = p.size() / n;
    for (std::size_t i = 0; i < n; ++i) {
        p.meanG[i] = p.meanG[i * step];
        if (p.hasTemperature()) p.temperatureC[i] = p.temperatureC[i * step];
    }
    p.meanG.resize(n);
    if (p.hasTemperature()) p.temperatureC.resize(n);
}

}  // namespace

class CalibrationTest : public QObject {
    Q_OBJECT
    SimulationOptions threeDays_;
    FeatureSet threeDayFeatures_;

    // The cases of the grouped robust fit (fit/robust_fit.cpp): groups of 512 points, and
    // a last group of 3, fewer than the 9 coefficients; with and without temperature.
    static void groupedFitCases() {
        QTest::addColumn<bool>("withTemperature");
        QTest::addColumn<int>("points");  // 0: all
        QTest::newRow("temperature") << true << 0;
        QTest::newRow("no temperature, the slopes held") << false << 0;
        QTest::newRow("a last group of 3") << true << 2 * 512 + 3;
        QTest::newRow("a last group of 3, no temperature") << false << 2 * 512 + 3;
    }
    // A case's still points of the three days: thinned to its count, a fifth pushed off.
    StillPoints groupedFitPoints(bool withTemperature, int points) const {
        StillPoints p = stillPoints(threeDayFeatures_);
        if (!withTemperature) p.temperatureC.clear();
        if (points > 0) thinTo(p, static_cast<std::size_t>(points));
        pushOutliers(p);
        return p;
    }

private slots:
    void initTestCase() {
        // Three days with temperature drift, 25 Hz, the default miscalibration.
        threeDays_.days = 3;
        threeDays_.rateHz = 25;
        threeDays_.seed = 11;
        threeDayFeatures_ = simulatedFeatures(threeDays_);
    }

    // Every method stops at its next iteration when cancelled, with no result.
    void aFitStopsWhenCancelled() {
        const StillPoints points =
            gatherStillPoints(threeDayFeatures_, selectStill(threeDayFeatures_, {}));
        std::atomic<bool> cancel{true};
        Progress progress;
        progress.cancel = &cancel;
        for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust}) {
            CalibrationOptions o;
            o.method = m;
            QVERIFY_THROWS_EXCEPTION(Cancelled, calibrate(points, o, progress));
            cancel = false;
            QVERIFY(calibrate(points, o, progress).fitted);
            cancel = true;
        }
    }

    void recoversTheTruth_data() {
        QTest::addColumn<int>("method");
        QTest::addColumn<double>("limitMg");
        // converged and robust: within 0.2 mg (GGIR's early stop: ggirStopsEarlier...).
        QTest::newRow("converged") << int(FitMethod::Converged) << 0.2;
        QTest::newRow("robust") << int(FitMethod::Robust) << 0.2;
    }
    void recoversTheTruth() {
        QFETCH(int, method);
        QFETCH(double, limitMg);
        CalibrationOptions options;
        options.method = FitMethod(method);
        const StillPoints points = stillPoints(threeDayFeatures_);
        const CalibrationResult r = calibrate(points, options);
        QVERIFY2(r.accepted, qPrintable(qcText(r)));
        QVERIFY(r.temperatureUsed);
        const double distanceMg =
            test::calibrationFunctionDistanceG(r.coefficients, threeDays_.truth, 20, 30) * 1000;
        qInfo(
            "%s: %zu still windows, error %.2f -> %.3f mg, %d iterations; calibration function "
            "within %.4f mg of the truth (raw -1..1 g, 20-30 °C)",
            methodName(r.method), points.size(), r.errorBeforeMg, r.errorAfterMg, r.iterations,
            distanceMg);
        QVERIFY2(distanceMg < limitMg, qPrintable(QString::number(distanceMg)));
        QVERIFY(r.standardError.has_value());
        // The estimate lies within 4 standard errors of the truth, in GGIR's form.
        for (int a = 0; a < 3; ++a) {
            const double se = r.standardError->scale[a];
            QVERIFY(se > 0);
            QVERIFY2(std::fabs(r.coefficients.scale[a] - threeDays_.truth.scale[a]) < 4 * se + 1e-5,
                     qPrintable(QString("axis %1: %2 vs %3, se %4")
                                    .arg(a)
                                    .arg(r.coefficients.scale[a])
                                    .arg(threeDays_.truth.scale[a])
                                    .arg(se)));
        }
    }

    // The grouped residual blocks reach the fit of one Huber-loss block per point, on
    // points with outliers (pushOutliers), where the loss decides the result.
    void robustIsCeresOwnHuberFit_data() { groupedFitCases(); }
    void robustIsCeresOwnHuberFit() {
        QFETCH(bool, withTemperature);
        QFETCH(int, points);
        const StillPoints p = groupedFitPoints(withTemperature, points);
        CalibrationOptions o;
        o.method = FitMethod::Robust;
        const CalibrationResult r = calibrate(p, o);
        QVERIFY(r.fitted);
        QCOMPARE(r.temperatureUsed, withTemperature);
        const Coefficients textbook = textbookRobustFit(p, r.coefficients.referenceTemperatureC, o);
        double largest = 0;
        for (int a = 0; a < 3; ++a)
            for (double d : {r.coefficients.offsetG[a] - textbook.offsetG[a],
                             r.coefficients.scale[a] - textbook.scale[a],
                             r.coefficients.temperatureCoefficientGPerC[a] -
                                 textbook.temperatureCoefficientGPerC[a]})
                largest = std::max(largest, std::fabs(d));
        // How far the plain least-squares fit lies: what the loss is worth here.
        o.robustLossScaleG = 1;
        const CalibrationResult plain = calibrate(p, o);
        const double lossEffect =
            std::fabs(plain.coefficients.offsetG[2] - r.coefficients.offsetG[2]);
        qInfo(
            "%zu points, %d iterations: the largest coefficient difference from one Huber "
            "block per point is %.2g; the loss moves the z offset by %.2g g",
            p.size(), r.iterations, largest, lossEffect);
        // Both stop by Ceres' tolerances, where rounding decides the last step: 1.6e-9 was
        // measured without temperature. 1e-7 g is still 3,000 times below the loss' effect.
        QVERIFY2(largest < 1e-7, qPrintable(QString::number(largest)));
        QVERIFY(lossEffect > 1e-4);
    }

    // The end point only shows that the gradients agree. The steps are the same when the
    // cost, J^T r and J^T J are: compared here away from the solution, where the loss
    // weighs a fifth of the points down, against one ceres::HuberLoss block per point.
    void robustGroupsGiveCeresOwnSteps_data() { groupedFitCases(); }
    void robustGroupsGiveCeresOwnSteps() {
        QFETCH(bool, withTemperature);
        QFETCH(int, points);
        const StillPoints p = groupedFitPoints(withTemperature, points);
        double referenceC = 0;
        std::vector<double> centredC;
        if (withTemperature) {
            for (double t : p.temperatureC)
                referenceC += t / static_cast<double>(p.size());
            for (double t : p.temperatureC)
                centredC.push_back(t - referenceC);
        }
        const fit::FitInput input{p.meanG, centredC, referenceC};
        const double lossScaleG = CalibrationOptions{}.robustLossScaleG;
        // Where a fit from identity passes on its way: near the truth, not at the optimum.
        double offset[3] = {-0.02, 0.015, 0.03}, scale[3] = {1.015, 0.99, 1.008},
               slope[3] = {0, 0, 0};
        if (withTemperature) slope[0] = 5e-4, slope[1] = -3e-4, slope[2] = 1e-3;

        ceres::Problem grouped;
        fit::addRobustResiduals(grouped, input, lossScaleG, offset, scale, slope);
        ceres::Problem textbook(sharedLoss());
        ceres::HuberLoss loss(lossScaleG);
        addTextbookResiduals(textbook, p, referenceC, &loss, offset, scale, slope);
        if (!withTemperature) {
            grouped.SetParameterBlockConstant(slope);
            textbook.SetParameterBlockConstant(slope);
        }
        const LocalModel a = localModel(grouped), b = localModel(textbook);
        std::size_t weighedDown = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            double norm2 = 0;
            for (int k = 0; k < 3; ++k) {
                const double v = (p.meanG[i][k] + offset[k]) * scale[k] +
                                 (withTemperature ? centredC[i] : 0.0) * slope[k];
                norm2 += v * v;
            }
            weighedDown += std::fabs(std::sqrt(norm2) - 1) > lossScaleG;
        }
        const double costDiff = std::fabs(a.cost - b.cost) / b.cost;
        const double gradientDiff = (a.gradient - b.gradient).norm() / b.gradient.norm();
        const double jtjDiff = (a.jtj - b.jtj).norm() / b.jtj.norm();
        qInfo(
            "%zu points, %zu beyond the loss scale: relative differences from one Huber "
            "block per point: cost %.1e, J^T r %.1e, J^T J %.1e (%d coefficients)",
            p.size(), weighedDown, costDiff, gradientDiff, jtjDiff, int(b.gradient.size()));
        QCOMPARE(a.gradient.size(), b.gradient.size());
        QVERIFY(weighedDown > p.size() / 10);
        QVERIFY2(costDiff < 1e-12, qPrintable(QString::number(costDiff)));
        QVERIFY2(gradientDiff < 1e-10, qPrintable(QString::number(gradientDiff)));
        QVERIFY2(jtjDiff < 1e-12, qPrintable(QString::number(jtjDiff)));
    }

    void ggirStopsEarlierThanConverged() {
        const StillPoints points = stillPoints(threeDayFeatures_);
        CalibrationOptions o;
        o.method = FitMethod::Ggir;
        const CalibrationResult ggir = calibrate(points, o);
        o.method = FitMethod::Converged;
        const CalibrationResult converged = calibrate(points, o);
        QVERIFY(ggir.iterations < converged.iterations);
        QVERIFY(converged.errorAfterMg < ggir.errorAfterMg);
        const double ggirMg =
            test::calibrationFunctionDistanceG(ggir.coefficients, threeDays_.truth) * 1000;
        const double convergedMg =
            test::calibrationFunctionDistanceG(converged.coefficients, threeDays_.truth) * 1000;
        qInfo(
            "ggir stops after %d iterations at %.3f mg on the still points, its calibration "
            "function %.2f mg from the truth; converged: %d iterations, %.3f mg, %.4f mg",
            ggir.iterations, ggir.errorAfterMg, ggirMg, converged.iterations,
            converged.errorAfterMg, convergedMg);
        QVERIFY(ggirMg > 10 * convergedMg);
    }

    void temperatureCanBeSwitchedOff() {
        CalibrationOptions o;
        o.useTemperature = false;
        const CalibrationResult r = calibrate(stillPoints(threeDayFeatures_), o);
        QVERIFY(r.fitted);
        QVERIFY(!r.temperatureUsed);
        QVERIFY(!r.coefficients.usesTemperature());
        QVERIFY(mentions(r, "switched off"));
    }

    void constantTemperatureIsNotUsed() {
        StillPoints p = stillPoints(threeDayFeatures_);
        for (double& t : p.temperatureC)
            t = 25.0;
        const CalibrationResult r = calibrate(p);
        QVERIFY(!r.temperatureUsed);
        QVERIFY(mentions(r, "less than 0.01 °C"));
    }

    void oneOrientationIsRefused() {
        SyntheticSource table(3, 25, false);
        const FileCalibration c = calibrateReader(table, PipelineOptions{});
        QVERIFY(c.still.windows.size() > 1000);
        QVERIFY(!c.result.fitted);
        QVERIFY(!c.result.accepted);
        QVERIFY(c.result.applied().isIdentity());
        QVERIFY2(mentions(c.result, "no still data with x below -0.3 g"),
                 qPrintable(qcText(c.result)));
        QVERIFY(mentions(c.result, "no still data with z above +0.3 g"));
    }

    void tooShortIsRefused() {
        SimulationOptions o;
        o.days = 15.0 / 1440;  // 15 minutes
        o.rateHz = 25;
        const FeatureSet f = simulatedFeatures(o);
        const CalibrationResult r = calibrate(stillPoints(f));
        QVERIFY(!r.fitted);
        QVERIFY2(mentions(r, "too short"), qPrintable(qcText(r)));
    }

    void tooFewStillWindowsIsRefused() {
        SyntheticSource moving(1, 25, true);
        const FileCalibration c = calibrateReader(moving, PipelineOptions{});
        QCOMPARE(c.still.windows.size(), std::size_t(0));
        QVERIFY(!c.result.accepted);
        QVERIFY2(mentions(c.result, "Too few still windows: 0 found"),
                 qPrintable(qcText(c.result)));
    }

    void fewStillWindowsWarn() {
        StillPoints p = stillPoints(threeDayFeatures_);
        // Keep 30 points spread over the recording.
        StillPoints few;
        few.completeHours = p.completeHours;
        for (std::size_t i = 0; i < p.size(); i += p.size() / 30) {
            few.meanG.push_back(p.meanG[i]);
            few.temperatureC.push_back(p.temperatureC[i]);
        }
        const CalibrationResult r = calibrate(few);
        QVERIFY(mentions(r, "fewer than 50"));
    }

    // The trap of docs/method.md 8: with free gains, gains -> 0 and an offset (in intercept form)
    // of length 1 put every point on one spot of the sphere with zero error. No method may return
    // it, and the QC refuses it.
    void theCollapseTrap() {
        const StillPoints points = stillPoints(threeDayFeatures_);
        // The collapse, written in our model: cal = (raw + offset) * scale with the gain
        // ~ -2e-10 and offset * scale = d, |d| = 1 (the early write-up's 0.53/0.62/0.58).
        const double d0[3] = {0.53, 0.62, 0.58};
        const double dn = std::sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
        Coefficients collapse;
        for (int a = 0; a < 3; ++a) {
            collapse.scale[a] = -2e-10;
            collapse.offsetG[a] = (d0[a] / dn) / collapse.scale[a];
        }
        const double trapErrorMg = calibrationErrorG(points, collapse) * 1000;
        const double rawErrorMg = calibrationErrorG(points, Coefficients{}) * 1000;
        qInfo("the trap: error %.2g mg with the collapse, %.2f mg raw", trapErrorMg, rawErrorMg);
        QVERIFY(trapErrorMg < 0.01);  // the trap is real: it "wins" on the error alone

        // The QC refuses it, naming the gains.
        const auto problems =
            acceptanceProblems(collapse, rawErrorMg, trapErrorMg, CalibrationOptions{});
        QVERIFY(!problems.empty());
        QCOMPARE(problems.front().code, std::string(finding::kScaleImplausible));

        // No method returns it, even with the sphere gate off on one-orientation data, where
        // the fit is least constrained.
        SyntheticSource table(3, 25, false);
        FeatureSet oneSide = extractFeatures(table, FeatureOptions{});
        for (const StillPoints& p : {points, stillPoints(oneSide)}) {
            for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust}) {
                CalibrationOptions o;
                o.method = m;
                o.gates.sphereCriterionG = -10;  // a criterion no data can fail: gate off
                const CalibrationResult r = calibrate(p, o);
                QVERIFY(r.fitted);
                // Every point keeps its own direction: the corrected points do not collapse.
                double spread = 0;
                for (int a = 0; a < 3; ++a)
                    spread = std::max(spread, std::fabs(r.coefficients.scale[a]));
                QVERIFY2(spread > 0.5, methodName(m));
                for (int a = 0; a < 3; ++a) {
                    const bool plausible = std::fabs(r.coefficients.scale[a] - 1) < 0.2 &&
                                           std::fabs(r.coefficients.offsetG[a]) < 0.41;
                    QVERIFY2(plausible || !r.accepted, methodName(m));
                }
            }
        }
    }

    void briefReportSaysWhatHappened() {
        const CalibrationResult r = calibrate(stillPoints(threeDayFeatures_));
        const std::string s = r.briefReport();
        QVERIFY2(s.find("robust") != std::string::npos && s.find("accepted") != std::string::npos,
                 s.c_str());
        QCOMPARE(r.findings.front().code, std::string(finding::kCalibrated));
        QVERIFY(r.qc().front().rfind("Accepted", 0) == 0);
    }
};

QTEST_APPLESS_MAIN(CalibrationTest)
#include "test_calibration.moc"
