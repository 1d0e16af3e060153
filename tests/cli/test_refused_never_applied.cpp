// SPDX-License-Identifier: GPL-3.0-or-later
// A refused fit is never applied, wherever the result goes. The recording is fitted and
// then refused by one rule alone (an x offset of 0.45 g, beyond omconvert's ±0.41 g), so
// its fitted coefficients are far from identity and applying them anywhere shows: the
// JSON's "applied", the corrected CSV (--force-identity writes the values as read), the
// GGIR CSV's row, and coefficients given from that result to another run.
#include <QtTest>

#include "cli_runner.h"

using namespace accelcal::test;

namespace {

// The numbers of a CSV file's data lines (after the header), column by column.
std::vector<std::vector<double>> numbersOf(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    f.readLine();
    std::vector<std::vector<double>> rows;
    while (!f.atEnd()) {
        std::vector<double> row;
        for (const QByteArray& field : f.readLine().trimmed().split(','))
            row.push_back(field.toDouble());
        rows.push_back(std::move(row));
    }
    return rows;
}

// The largest difference of x, y or z between two CSV files of the same samples, in g
// (infinite when their lengths differ).
double worstDifferenceG(const std::vector<std::vector<double>>& a,
                        const std::vector<std::vector<double>>& b) {
    if (a.size() != b.size() || a.empty()) return INFINITY;
    double worstG = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t k = 1; k <= 3; ++k)
            worstG = std::max(worstG, std::fabs(a[i][k] - b[i][k]));
    return worstG;
}

void verifyIdentity(const nlohmann::json& c, const char* where) {
    for (int a = 0; a < 3; ++a) {
        QVERIFY2(c["offset_g"][a].get<double>() == 0, where);
        QVERIFY2(c["scale"][a].get<double>() == 1, where);
        QVERIFY2(c["temperature_coefficient_g_per_c"][a].get<double>() == 0, where);
    }
}

}  // namespace

class RefusedNeverAppliedTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString recording_, out_;

private slots:
    void initTestCase() {
        recording_ = dir_.filePath("offset.csv");
        out_ = dir_.filePath("out");
        QCOMPARE(cli({"simulate", "--days", "2", "--rate", "10", "--offset", "0.45,0.01,-0.02",
                      "--quiet", recording_})
                     .exitCode,
                 0);
        const CliRun r = cli(
            {"calibrate", recording_, "--out", out_, "--corrected", "--force-identity", "--quiet"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    }

    void theResultHoldsTheFitAndAppliesIdentity() {
        const auto result = readJson(outputOf(out_, "offset.csv", ".calibration.json"));
        QCOMPARE(result["accepted"].get<bool>(), false);
        QCOMPARE(result["fitted"].get<bool>(), true);
        std::vector<std::string> refusals;
        for (const auto& f : result["findings"])
            if (f["kind"] == "refusal") refusals.push_back(f["code"]);
        QCOMPARE(refusals, std::vector<std::string>{"offset_implausible"});
        // The fit found the offset ...
        QVERIFY(std::fabs(result["offset_g"][0].get<double>() - 0.45) < 0.02);
        // ... and nothing of it is applied, in any of the forms the result gives.
        verifyIdentity(result["applied"], "the JSON's applied");
        const auto& forms = result["applied_in_other_forms"];
        QCOMPARE(forms["biobank_options"].get<std::string>(),
                 std::string("--calOffset 0 0 0 --calSlope 1 1 1 --calTemp 0 0 0"));
        for (const char* axis : {"x", "y", "z"}) {
            const std::string name = std::string("Calib") + axis;
            QCOMPARE(forms["actipy_info"][name + "Intercept"].get<double>(), 0.0);
            QCOMPARE(forms["actipy_info"][name + "Slope"].get<double>(), 1.0);
            QCOMPARE(forms["actipy_info"][name + "SlopeT"].get<double>(), 0.0);
        }
    }

    void theCorrectedFileHoldsTheValuesAsRead() {
        const auto raw = numbersOf(recording_);
        const auto corrected = numbersOf(outputOf(out_, "offset.csv", ".corrected.csv"));
        QCOMPARE(corrected.size(), raw.size());
        QVERIFY(raw.size() > 1000000);
        const double worstG = worstDifferenceG(corrected, raw);
        QVERIFY2(worstG < 1e-9, qPrintable(QString("the worst value moved by %1 g").arg(worstG)));
    }

    void theGgirRowIsIdentity() {
        QFile f(QDir(out_).filePath("accelcal-ggir-coefficients.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 2);  // the header and the refused file's row
        const QList<QByteArray> row = lines[1].split(',');
        QCOMPARE(row[0], QByteArray("\"offset.csv\""));
        for (int k = 1; k <= 3; ++k)
            QCOMPARE(row[k].toDouble(), 1.0);  // scale
        for (int k = 4; k <= 9; ++k)
            QCOMPARE(row[k].toDouble(), 0.0);  // offset, temperature
    }

    // The refused result handed back as given coefficients: what it gives is what it
    // applied, identity, so the corrected file again holds the values as read.
    void aRefusedResultGivesItsAppliedIdentity() {
        const QString again = dir_.filePath("again");
        const CliRun r = cli({"calibrate", recording_, "--out", again, "--corrected",
                              "--coefficients", outputOf(out_, "offset.csv", ".calibration.json")});
        QVERIFY2(r.exitCode == 0 && r.out.contains("(applied coefficients)"),
                 qPrintable(r.out + r.err));
        const double worstG = worstDifferenceG(
            numbersOf(outputOf(again, "offset.csv", ".corrected.csv")), numbersOf(recording_));
        QVERIFY2(worstG < 1e-9, qPrintable(QString("the worst value moved by %1 g").arg(worstG)));
        verifyIdentity(readJson(outputOf(again, "offset.csv", ".calibration.json"))["applied"],
                       "the applied of coefficients given from a refusal");
    }
};

QTEST_GUILESS_MAIN(RefusedNeverAppliedTest)
#include "test_refused_never_applied.moc"
