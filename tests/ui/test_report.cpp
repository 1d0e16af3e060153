// SPDX-License-Identifier: GPL-3.0-or-later
// The PNG report, drawn for the simulated sample as the command line draws it: its
// size, its figures against the JSON result, pixel statistics of each panel (the
// spheres are not empty), a refused calibration, and a baseline image compared with a
// tolerance (as F3D does). ACCELCAL_UPDATE_BASELINES=1 rewrites the baseline.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "report.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

// Pixels of region that pass test.
template <typename Test>
int countPixels(const QImage& image, const QRect& region, Test test) {
    int n = 0;
    for (int y = region.top(); y <= region.bottom(); ++y)
        for (int x = region.left(); x <= region.right(); ++x)
            n += test(image.pixelColor(x, y)) ? 1 : 0;
    return n;
}
bool orange(const QColor& c) {
    return c.red() > 190 && c.green() > 80 && c.green() < 170 && c.blue() < 100;
}
bool blue(const QColor& c) {
    return c.blue() > 150 && c.red() < 90 && c.green() < 150;
}
bool sphereGrey(const QColor& c) {
    return std::abs(c.red() - c.green()) < 14 && std::abs(c.green() - c.blue()) < 14 &&
           c.red() > 120 && c.red() < 240;
}

// Share of pixels that differ clearly, at a quarter of the size (small shifts of
// antialiased edges and text do not count; a missing panel or a moved plot does).
double differingShare(const QImage& a, const QImage& b) {
    const QImage x = a.scaled(400, 300, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
                         .convertToFormat(QImage::Format_RGB32);
    const QImage y = b.scaled(400, 300, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
                         .convertToFormat(QImage::Format_RGB32);
    int differ = 0;
    for (int r = 0; r < 300; ++r)
        for (int c = 0; c < 400; ++c) {
            const QColor p = x.pixelColor(c, r), q = y.pixelColor(c, r);
            differ += std::max({std::abs(p.red() - q.red()), std::abs(p.green() - q.green()),
                                std::abs(p.blue() - q.blue())}) > 48;
        }
    return differ / (400.0 * 300.0);
}

FileCalibration calibrateSimulation(const QString& path, double days) {
    SimulationOptions o;
    o.days = days;
    o.rateHz = 30;
    o.seed = 20261214;  // the bundled sample's recipe
    writeSimulatedCsv(o, path.toStdString());
    return calibrateFile(path.toStdString(), {});
}

}  // namespace

class ReportTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    FileCalibration sample_;
    Report report_;

private slots:
    void initTestCase() {
        sample_ = calibrateSimulation(dir_.filePath("accelcal-sample.csv"), 2);
        QVERIFY(sample_.result.accepted);
        QElapsedTimer t;
        t.start();
        report_ = renderReport(sample_);
        qInfo("report drawn in %lld ms", static_cast<long long>(t.elapsed()));
        report_.image.save(
            QDir(QCoreApplication::applicationDirPath()).filePath("report-sample.png"));
    }

    void itsFiguresAreTheResults() {
        QCOMPARE(report_.image.size(), QSize(1600, 1200));
        const auto j = nlohmann::json::parse(resultToJson(sample_));
        const auto& f = report_.figures;
        const char* axes[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            QVERIFY(f.at(QString("offset_") + axes[a])
                        .startsWith(QString::number(j["offset_g"][a].get<double>(), 'f', 5)));
            QVERIFY(f.at(QString("scale_") + axes[a])
                        .startsWith(QString::number(j["scale"][a].get<double>(), 'f', 5)));
            QVERIFY(f.at(QString("slope_") + axes[a])
                        .startsWith(QString::number(
                            j["temperature_coefficient_g_per_c"][a].get<double>(), 'f', 6)));
            QVERIFY(f.at(QString("intercept_") + axes[a])
                        .startsWith(QString::number(
                            j["intercept_form"]["intercept_g"][a].get<double>(), 'f', 5)));
            QVERIFY(f.at(QString("offset_") + axes[a])
                        .contains("±"));  // standard errors (jackknife over orientations)
        }
        QCOMPARE(f.at("error_before_mg"),
                 QString::number(j["error_before_mg"].get<double>(), 'f', 2));
        QCOMPARE(f.at("error_after_mg"),
                 QString::number(j["error_after_mg"].get<double>(), 'f', 2));
        QCOMPARE(f.at("still_windows"), QString::number(j["still_windows"].get<int>()));
        QCOMPARE(f.at("verdict"), QString("accepted"));
        // The identifiability figures and the reader's notes are on the page too.
        QCOMPARE(f.at("calibration_uncertainty_mg"),
                 QString::number(j["calibration_uncertainty_mg"].get<double>(), 'f', 2));
        QCOMPARE(f.at("distinct_orientations"),
                 QString::number(j["distinct_orientations"].get<int>()));
        QCOMPARE(f.at("norm_sd_after_mg"),
                 QString::number(j["norm_sd_after_mg"].get<double>(), 'f', 2));
        QVERIFY(f.at("notes").startsWith("Reading: "));
        QCOMPARE(f.at("file"), QString("accelcal-sample.csv"));
        // The same figures travel in the PNG.
        const QString png = dir_.filePath("report.png");
        writeReportPng(sample_, png.toStdString());
        const QImage read(png);
        QCOMPARE(read.size(), QSize(1600, 1200));
        for (const auto& [key, value] : f)
            QCOMPARE(read.text(key), value);
    }

    void everyPanelIsDrawn() {
        const QImage& im = report_.image;
        const QRect before(33, 547, 398, 398), after(33 + 424, 547, 398, 398);
        const int beforeOrange = countPixels(im, before, orange),
                  afterBlue = countPixels(im, after, blue);
        const int beforeGrey = countPixels(im, before, sphereGrey),
                  afterOrange = countPixels(im, after, orange);
        const QRect time(92, 192, 1466, 266);
        const int red = countPixels(im, time, [](const QColor& c) {
            return c.red() > 190 && c.green() < 110 && c.blue() < 110;
        });
        const int band =
            countPixels(im, time, [](const QColor& c) { return c == QColor(216, 238, 222); });
        const QRect histogram(914, 550, 650, 190);
        const int bars = countPixels(im, histogram, [](const QColor& c) {
            return c.blue() > 180 && c.red() < 190 && c.red() > 100;
        });
        qInfo(
            "before: %d orange, %d grey pixels; after: %d blue, %d orange; time plot: %d red, %d "
            "shaded; "
            "histogram: %d bar pixels",
            beforeOrange, beforeGrey, afterBlue, afterOrange, red, band, bars);
        QVERIFY(beforeOrange > 100);
        QVERIFY(beforeGrey > 30000);  // the sphere fills much of its frame
        QVERIFY(afterBlue > 100);
        QVERIFY(afterOrange * 3 <
                beforeOrange);  // only the corrected layer after (axes blend to orange a little)
        QVERIFY(red > 5000);
        QVERIFY(band > 50000);  // the still windows, shaded
        QVERIFY(bars > 500);
    }

    void matchesTheBaseline() {
        const QString baseline = QString(ACCELCAL_BASELINE_DIR) + "/report-sample.png";
        if (qEnvironmentVariableIsSet("ACCELCAL_UPDATE_BASELINES")) {
            QVERIFY(report_.image.save(baseline));
            QSKIP("baseline rewritten");
        }
        const QImage expected(baseline);
        QVERIFY2(!expected.isNull(), qPrintable("no baseline at " + baseline +
                                                " (ACCELCAL_UPDATE_BASELINES=1 writes it)"));
        QCOMPARE(expected.size(), report_.image.size());
        const double share = differingShare(report_.image, expected);
        qInfo("%.3f %% of the (quarter-size) pixels differ from the baseline", share * 100);
        QVERIFY(share < 0.01);
    }

    void aRefusedCalibrationSaysSo() {
        const FileCalibration shortOne = calibrateSimulation(dir_.filePath("lab.csv"), 0.02);
        QVERIFY(!shortOne.result.accepted);
        const Report r = renderReport(shortOne);
        QCOMPARE(r.figures.at("verdict"), QString("refused"));
        QCOMPARE(r.figures.at("offset_x"), QString("–"));
        QVERIFY2(r.figures.at("qc").contains("do not cover the sphere"),
                 qPrintable(r.figures.at("qc")));
        const QRect verdict(900, 1045, 660, 120);
        const int red = countPixels(r.image, verdict,
                                    [](const QColor& c) { return c == QColor(252, 228, 228); });
        QVERIFY(red > 20000);  // the verdict box is red
    }
};

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    ReportTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_report.moc"
