// SPDX-License-Identifier: GPL-3.0-or-later
// Every acceptance rule and gate just inside and just outside its limit: inside, no
// refusal; outside, the refusal's own code, alone. And through calibrate(): a fit
// refused by one rule keeps its coefficients for the result and applies identity.
#include <QtTest>

#include <cmath>

#include "accelcal/calibration.h"
#include "accelcal/coefficient_files.h"

using namespace accelcal;

namespace {

std::vector<std::string> codesOf(const std::vector<Finding>& findings) {
    std::vector<std::string> codes;
    for (const Finding& f : findings)
        codes.push_back(f.code);
    return codes;
}

const std::vector<std::string> kNone;
std::vector<std::string> only(std::string_view code) {
    return {std::string(code)};
}

// Still means of a sensor with these errors, seen from `count` directions spread over the
// sphere (a Fibonacci lattice), with a little deterministic noise.
StillPoints pointsOf(const Coefficients& truth, int count = 300) {
    StillPoints p;
    p.completeHours = 48;
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1 - 2 * (i + 0.5) / count, r = std::sqrt(1 - z * z);
        const Vec3 g{r * std::cos(golden * i), r * std::sin(golden * i), z};
        Vec3 raw;
        for (int a = 0; a < 3; ++a)  // true = (raw + offset) * scale
            raw[a] = g[a] / truth.scale[a] - truth.offsetG[a] + 0.002 * std::sin(7.3 * i + a);
        p.meanG.push_back(raw);
    }
    return p;
}

bool same(const Coefficients& a, const Coefficients& b) {
    return a.offsetG == b.offsetG && a.scale == b.scale &&
           a.temperatureCoefficientGPerC == b.temperatureCoefficientGPerC;
}

Coefficients miscalibration() {
    Coefficients c;
    c.offsetG = {0.03, -0.02, 0.015};
    c.scale = {1.02, 0.985, 1.01};
    return c;
}

}  // namespace

class AcceptanceRulesTest : public QObject {
    Q_OBJECT

private slots:
    void eachCoefficientBoundRefusesJustOutsideIt() {
        const CalibrationOptions o;
        struct Bound {
            std::string_view code;
            double limit;
            void (*set)(Coefficients&, int axis, double deviation);
        };
        const Bound bounds[] = {
            {finding::kOffsetImplausible, o.maxOffsetG,
             [](Coefficients& c, int a, double d) { c.offsetG[a] = d; }},
            {finding::kScaleImplausible, o.maxScaleDeviation,
             [](Coefficients& c, int a, double d) { c.scale[a] = 1 + d; }},
            {finding::kTemperatureSlopeImplausible, o.maxTemperatureCoefficientGPerC,
             [](Coefficients& c, int a, double d) {
                 c.temperatureCoefficientGPerC[a] = d;
                 c.referenceTemperatureC = 25;
             }},
        };
        for (const Bound& b : bounds)
            for (int axis = 0; axis < 3; ++axis)
                for (double sign : {1.0, -1.0}) {
                    Coefficients inside, outside;
                    b.set(inside, axis, sign * b.limit * (1 - 1e-6));
                    b.set(outside, axis, sign * b.limit * (1 + 1e-6));
                    const QString what = QString("%1, axis %2, sign %3")
                                             .arg(QString::fromUtf8(b.code.data(), b.code.size()))
                                             .arg(axis)
                                             .arg(sign);
                    QVERIFY2(codesOf(acceptanceProblems(inside, 5, 1, o)) == kNone,
                             qPrintable(what));
                    QVERIFY2(codesOf(acceptanceProblems(outside, 5, 1, o)) == only(b.code),
                             qPrintable(what));
                }
    }

    void theErrorAfterMustBeBelowTheLimit() {
        const CalibrationOptions o;
        const Coefficients c;
        QCOMPARE(codesOf(acceptanceProblems(c, 50, o.acceptErrorMg * (1 - 1e-9), o)), kNone);
        QCOMPARE(codesOf(acceptanceProblems(c, 50, o.acceptErrorMg, o)),
                 only(finding::kErrorTooHigh));  // "below": the limit itself is refused
        QCOMPARE(codesOf(acceptanceProblems(c, 50, o.acceptErrorMg * (1 + 1e-6), o)),
                 only(finding::kErrorTooHigh));
    }

    void theErrorMayNotIncreaseBeyondItsResolution() {
        const CalibrationOptions o;
        const Coefficients c;
        QCOMPARE(codesOf(acceptanceProblems(c, 5, 4, o)), kNone);
        QCOMPARE(codesOf(acceptanceProblems(c, 5, 5 + kErrorResolutionMg * 0.999, o)), kNone);
        QCOMPARE(codesOf(acceptanceProblems(c, 5, 5 + kErrorResolutionMg * 1.001, o)),
                 only(finding::kErrorIncreased));
    }

    void whatIsNotFiniteIsRefusedForThatAlone() {
        const CalibrationOptions o;
        Coefficients c;
        QCOMPARE(codesOf(acceptanceProblems(c, 5, std::nan(""), o)), only(finding::kNotFinite));
        for (int axis = 0; axis < 3; ++axis) {
            c = {};
            c.scale[axis] = std::nan("");
            QCOMPARE(codesOf(acceptanceProblems(c, 5, 1, o)), only(finding::kNotFinite));
            c = {};
            c.offsetG[axis] = INFINITY;
            QCOMPARE(codesOf(acceptanceProblems(c, 5, 1, o)), only(finding::kNotFinite));
        }
    }

    void theGatesAtTheirLimits() {
        const GateOptions o;
        // The six faces in turn: the sphere covered from the sixth point on.
        StillPoints p;
        p.completeHours = o.minCompleteHours;
        for (std::size_t i = 0; i < o.minStillWindows; ++i) {
            Vec3 m{0, 0, 0};
            m[(i % 6) / 2] = i % 2 ? -1.0 : 1.0;
            p.meanG.push_back(m);
        }
        QCOMPARE(codesOf(checkGates(p, o).problems), kNone);  // exactly at every limit
        StillPoints fewer = p;
        fewer.meanG.pop_back();
        QCOMPARE(codesOf(checkGates(fewer, o).problems), only(finding::kTooFewStillWindows));
        StillPoints shorter = p;
        shorter.completeHours = o.minCompleteHours - 1e-6;
        QCOMPARE(codesOf(checkGates(shorter, o).problems), only(finding::kTooShort));
        // The sphere: every axis needs a mean beyond -c and one beyond +c.
        for (int axis = 0; axis < 3; ++axis)
            for (double sign : {1.0, -1.0}) {
                StillPoints edge = p;
                for (Vec3& m : edge.meanG)
                    if (m[axis] == sign) m[axis] = sign * o.sphereCriterionG * (1 + 1e-6);
                QCOMPARE(codesOf(checkGates(edge, o).problems), kNone);
                for (Vec3& m : edge.meanG)
                    if (std::fabs(m[axis]) > 0.1 && (m[axis] > 0) == (sign > 0))
                        m[axis] = sign * o.sphereCriterionG * (1 - 1e-6);
                QCOMPARE(codesOf(checkGates(edge, o).problems), only(finding::kSphereNotCovered));
            }
    }

    // Through calibrate(): each limit set just above and just below what this fit gives.
    // Refused by that rule alone, the result keeps the fitted coefficients (they are
    // shown) and applies identity.
    void aFitRefusedByOneRuleAppliesIdentity() {
        const StillPoints points = pointsOf(miscalibration());
        const CalibrationResult fit = calibrate(points);
        QVERIFY2(fit.accepted, fit.briefReport().c_str());
        QVERIFY(std::fabs(fit.coefficients.offsetG[0] - 0.03) < 0.002);
        QVERIFY(same(fit.applied(), fit.coefficients));

        struct Limit {
            std::string_view code;
            double value;
            void (*set)(CalibrationOptions&, double);
        };
        const Limit limits[] = {
            {finding::kErrorTooHigh, fit.errorAfterMg,
             [](CalibrationOptions& o, double v) { o.acceptErrorMg = v; }},
            {finding::kUncertaintyTooHigh, fit.calibrationUncertaintyMg,
             [](CalibrationOptions& o, double v) { o.identifiability.maxUncertaintyMg = v; }},
            {finding::kOffsetImplausible, fit.coefficients.offsetG[0],
             [](CalibrationOptions& o, double v) { o.maxOffsetG = v; }},
            {finding::kScaleImplausible,
             std::fabs(fit.coefficients.scale[0] - 1),  // the largest gain error
             [](CalibrationOptions& o, double v) { o.maxScaleDeviation = v; }},
        };
        for (const Limit& l : limits) {
            const QString what = QString::fromUtf8(l.code.data(), l.code.size());
            CalibrationOptions loose, tight;
            l.set(loose, l.value * 1.001);
            l.set(tight, l.value * 0.999);
            const CalibrationResult accepted = calibrate(points, loose);
            QVERIFY2(accepted.accepted, qPrintable(what));
            const CalibrationResult refused = calibrate(points, tight);
            QVERIFY2(refused.fitted && !refused.accepted, qPrintable(what));
            std::vector<std::string> refusals;
            for (const Finding& f : refused.findings)
                if (f.kind == FindingKind::Refusal) refusals.push_back(f.code);
            QVERIFY2(refusals == only(l.code), qPrintable(what));
            QCOMPARE(refused.findings.front().code, std::string(finding::kRefused));
            QVERIFY2(same(refused.coefficients, accepted.coefficients), qPrintable(what));
            QVERIFY2(refused.applied().isIdentity(), qPrintable(what));
            // The record the GUI's Save, Python's to_ggir() and the batch's tables are
            // made of: identity, with the fit's errors and its refusal said.
            const CoefficientRecord record = recordOf(refused, "refused.csv", 48);
            QVERIFY2(record.coefficients.isIdentity() && !record.accepted, qPrintable(what));
            QVERIFY2(ggirCsvRow(record).starts_with("\"refused.csv\",1,1,1,0,0,0,0,0,0,"),
                     ggirCsvRow(record).c_str());
        }
    }
};

QTEST_GUILESS_MAIN(AcceptanceRulesTest)
#include "test_acceptance_rules.moc"
