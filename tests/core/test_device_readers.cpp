// SPDX-License-Identifier: GPL-3.0-or-later
// The device readers on the real files of ../shared/data, against the values other
// readers produced (../shared/data/PROVENANCE.md, docs/formats.md, and the peers' own tests:
// GGIRread, GGIR, read.gt3x, pygt3x, AGread, GENEAcore). Times are the devices' naive local clocks;
// GGIRread's Europe/Berlin or London values are converted to those.
#include <QtTest>

#include <zip.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "accelcal/datetime.h"
#include "accelcal/formats.h"
#include "accelcal/pipeline.h"
#include "accelcal/readers.h"
#include "posture_study.h"
#include "test_support.h"

using namespace accelcal;

namespace {

double naive(int y, unsigned mo, unsigned d, int h, int mi, double s) {
    return static_cast<double>(daysFromCivil(y, mo, d) * 86400 + h * 3600 + mi * 60) + s;
}

double sumXyz(const SampleChunk& c, std::size_t from = 0, std::size_t to = SIZE_MAX) {
    double s = 0;
    const std::size_t end = std::min(to, c.size());
    const float *x = c.x.data(), *y = c.y.data(), *z = c.z.data();
    for (std::size_t i = from; i < end; ++i)
        s += double(x[i]) + double(y[i]) + double(z[i]);
    return s;
}

bool hasNote(const RecordingInfo& info, const char* text) {
    for (const std::string& n : info.notes)
        if (n.find(text) != std::string::npos) return true;
    return false;
}

#define EXPECT_ERROR(path, text)                                            \
    do {                                                                    \
        const std::string message = test::readError(path);                  \
        QVERIFY2(message.find(text) != std::string::npos, message.c_str()); \
        QVERIFY2(message.find(path) == 0, "the message names the file");    \
    } while (0)

}  // namespace

class DeviceReadersTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    std::string copyTruncated(const std::string& from, const char* name, qint64 bytes) {
        QFile in(QString::fromStdString(from));
        in.open(QIODevice::ReadOnly);
        const std::string to = dir_.filePath(name).toStdString();
        QFile out(QString::fromStdString(to));
        out.open(QIODevice::WriteOnly);
        out.write(in.read(bytes));
        return to;
    }

private slots:
    // ---- Axivity .cwa --------------------------------------------------------------
    void ax3() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile.cwa");
        QCOMPARE(detectFormat(path).name, std::string("cwa"));
        const test::Recording r = test::readAllSamples(path);
        const SampleChunk& s = r.samples;
        QCOMPARE(r.info.device, std::string("Axivity AX3"));
        QCOMPARE(r.info.serial, std::string("39434"));  // GGIR's deviceSerialNumber
        QCOMPARE(r.info.nominalRateHz, 100.0);
        QCOMPARE(s.size(), std::size_t(145 * 120));  // 145 blocks of 120 packed samples
        QCOMPARE(r.info.timeZone, std::string("local time, zone unknown"));
        QCOMPARE(r.info.metadata.at("annotation _p"), std::string("right wrist"));
        // Block 0 starts at 10:55:06.000488 (GGIRread: time[5] of the whole file = .040).
        QVERIFY(std::fabs(s.timeS[0] - naive(2019, 2, 26, 10, 55, 6.000488)) < 1e-5);
        QCOMPARE(s.x[0], 0.328125f);  // = GGIR's OmGui CSV export, row 1
        QCOMPARE(s.temperatureC[0], 25.5859375f);
        // Block 1: x = 196/256, y[3] = -0.3125, 26.46484 °C, at 10:55:07.215 (GGIRread).
        QCOMPARE(s.x[120], 0.765625f);
        QCOMPARE(s.y[123], -0.3125f);
        QCOMPARE(s.temperatureC[120], 26.46484375f);
        QVERIFY(std::fabs(s.timeS[120] - naive(2019, 2, 26, 10, 55, 7.215)) < 5e-4);
        // The true rate differs from the nominal: 17400 samples over 175.98 s.
        QVERIFY(std::fabs(s.timeS.back() - s.timeS.front() - 175.98) < 0.01);
        QVERIFY(r.info.notes.empty());
    }

    void ax3CorruptBlocksAreSkippedAndReported() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile_corrupt_blocks_0_13_14_142_143_144.cwa");
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(r.samples.size(), std::size_t(139 * 120));
        QVERIFY2(hasNote(r.info,
                         "6 blocks failed their checksum and were skipped (data blocks 0, 13, 14, "
                         "142, 143, 144)"),
                 r.info.notes.empty() ? "no notes" : r.info.notes[0].c_str());
        // The first good block is block 1; the missing blocks 13-14 leave a ~3.6 s gap.
        QCOMPARE(r.samples.x[0], 0.765625f);
        double largestStep = 0;
        for (std::size_t i = 1; i < r.samples.size(); ++i)
            largestStep = std::max(largestStep, r.samples.timeS[i] - r.samples.timeS[i - 1]);
        QVERIFY2(largestStep > 2.4 && largestStep < 2.5, qPrintable(QString::number(largestStep)));
    }

    void ax6AccelerometerOnly() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax6_testfile.cwa");
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(r.info.device, std::string("Axivity AX6"));
        QCOMPARE(r.samples.size(), std::size_t(283 * 40));
        QCOMPARE(r.info.metadata.at("gyroscope"), std::string("250 dps, not used for calibration"));
        QVERIFY(std::fabs(r.samples.timeS[0] - naive(2019, 12, 23, 21, 4, 6.699792)) < 1e-5);
        QVERIFY(std::fabs(r.samples.timeS[40] - naive(2019, 12, 23, 21, 4, 7.103723)) < 1e-5);
        QCOMPARE(r.samples.temperatureC[40], 27.34375f);
        // Accelerometer, not gyroscope: GGIR's OmGui export row 1 is (0.007324, 0.071289,
        // 0.008789).
        QVERIFY(std::fabs(r.samples.x[0] - 0.007324) < 5e-7);
        QVERIFY(std::fabs(r.samples.y[0] - 0.071289) < 5e-7);
        QVERIFY(std::fabs(r.samples.z[0] - 0.008789) < 5e-7);
    }

    void ax3At200HzAndAx6At2000dps() {
        ACCELCAL_SHARED_FILE(ax3, "data/cwa/skdh_ax3_sample.cwa");
        const test::Recording a = test::readAllSamples(ax3);
        QCOMPARE(a.info.nominalRateHz, 200.0);
        QCOMPARE(a.samples.size(), std::size_t(58800));
        QCOMPARE(a.samples.x[0], -0.09375f);
        QCOMPARE(a.samples.y[0], -0.203125f);
        QCOMPARE(a.samples.z[0], 0.953125f);
        ACCELCAL_SHARED_FILE(ax6, "data/cwa/skdh_ax6_sample.cwa");
        const test::Recording b = test::readAllSamples(ax6);
        QCOMPARE(b.samples.size(), std::size_t(10360));
        QCOMPARE(b.info.metadata.at("gyroscope"),
                 std::string("2000 dps, not used for calibration"));
        QVERIFY(std::fabs(b.samples.x[0] + 0.5186) < 1e-4);
    }

    void cwaGzipAndTruncatedAndWrong() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile.cwa");
        // .cwa.gz is read directly.
        const std::string gz = dir_.filePath("ax3.cwa.gz").toStdString();
        QVERIFY(QProcess::execute("sh", {"-c", QString("gzip -c '%1' > '%2'")
                                                   .arg(QString::fromStdString(path),
                                                        QString::fromStdString(gz))}) == 0);
        QCOMPARE(test::readAllSamples(gz).samples.size(), std::size_t(17400));
        // Content, not the name, says what a file is.
        const std::string renamed = copyTruncated(path, "looks-like.csv", 1 << 20);
        QCOMPARE(detectFormat(renamed).name, std::string("cwa"));
        // Cut in the header, and cut inside a block.
        EXPECT_ERROR(copyTruncated(path, "cut-header.cwa", 700),
                     "its 1024-byte header is incomplete");
        const test::Recording cut =
            test::readAllSamples(copyTruncated(path, "cut-block.cwa", 1024 + 10 * 512 + 100));
        QCOMPARE(cut.samples.size(), std::size_t(10 * 120));
        QVERIFY(hasNote(cut.info, "partial block of 100 bytes"));
        // A header and nothing else.
        EXPECT_ERROR(copyTruncated(path, "header-only.cwa", 1024), "no readable data blocks");
    }

    // ---- GENEActiv .bin -------------------------------------------------------------
    void geneactiv() {
        ACCELCAL_SHARED_FILE(path, "data/geneactiv/GENEActiv_testfile.bin");
        QCOMPARE(detectFormat(path).name, std::string("bin"));
        const test::Recording r = test::readAllSamples(path);
        const SampleChunk& s = r.samples;
        QCOMPARE(r.info.nominalRateHz, 85.7);
        QCOMPARE(r.info.serial, std::string("012967"));
        QCOMPARE(r.info.device, std::string("GENEActiv 1.1"));
        QCOMPARE(r.info.timeZone, std::string("local time (GMT +01:00)"));
        QCOMPARE(s.size(), std::size_t(16 * 300 + 231));  // 17 pages, the last one cut
        QVERIFY(hasNote(r.info, "The header claims 222048 pages; the file holds 17."));
        QVERIFY(hasNote(r.info, "cut short: 231 of 300 samples"));
        // GGIRread: first sample at the first page time 10:12:54.500, z[300] = -0.808364, 21.5 °C.
        QVERIFY(std::fabs(s.timeS[0] - naive(2013, 5, 30, 10, 12, 54.5)) < 1e-6);
        QVERIFY(std::fabs(s.z[299] + 0.808364) < 1e-6);
        QCOMPARE(s.temperatureC[0], 21.5f);
        QVERIFY(std::fabs(s.x[0] - 0.740522) < 1e-6);
        // Samples count on at 85.7 Hz across pages (page 2 is 3.50 s later).
        QVERIFY(std::fabs(s.timeS[300] - s.timeS[0] - 300 / 85.7) < 1e-6);
        // GGIR (GENEAread): the sum of x + y + z over pages 1-3 is -467.59.
        QCOMPARE(std::round(sumXyz(s, 0, 900) * 100) / 100, -467.59);
    }

    void geneactivVariants() {
        ACCELCAL_SHARED_FILE(lf, "data/geneactiv/skdh_gnactv_sample.bin");
        const test::Recording a = test::readAllSamples(lf);  // LF line endings
        QCOMPARE(a.samples.size(), std::size_t(900));
        QCOMPARE(a.info.timeZone, std::string("local time (GMT -04:00)"));
        ACCELCAL_SHARED_FILE(old, "data/geneactiv/GENEAread_TESTfile.bin");
        const test::Recording b = test::readAllSamples(old);  // header start time 0000-00-00
        QCOMPARE(b.samples.size(), std::size_t(104 * 300));
        QVERIFY(std::fabs(b.samples.timeS[0] - naive(2012, 5, 23, 16, 47, 50)) < 1e-6);
        // GENEAread's read.bin values for samples 1, 21, 41, 61.
        const double expected[4][3] = {{0.023516, -0.887283, -0.100785},
                                       {0.027462, -0.933668, -0.140047},
                                       {0.035354, -1.150135, -0.030114},
                                       {0.070865, -3.229764, -0.619042}};
        for (int k = 0; k < 4; ++k) {
            QVERIFY(std::fabs(b.samples.x[20 * k] - expected[k][0]) < 1e-6);
            QVERIFY(std::fabs(b.samples.y[20 * k] - expected[k][1]) < 1e-6);
            QVERIFY(std::fabs(b.samples.z[20 * k] - expected[k][2]) < 1e-6);
        }
        QCOMPARE(b.samples.temperatureC[0], 25.8f);
        ACCELCAL_SHARED_FILE(rate667,
                             "data/geneactiv/GENEAcore_1008667Hz.bin");  // new firmware, "66.70 Hz"
        const test::Recording c = test::readAllSamples(rate667);
        QCOMPARE(c.info.nominalRateHz, 66.7);
        QCOMPARE(c.samples.size(), std::size_t(293 * 300));
        ACCELCAL_SHARED_FILE(incomplete, "data/geneactiv/GENEAcore_Incomplete_bin_file.bin");
        const test::Recording d = test::readAllSamples(incomplete);
        QCOMPARE(d.samples.size(), std::size_t(9 * 300));
        QVERIFY(hasNote(d.info, "The last page has no sample data."));
        ACCELCAL_SHARED_FILE(one, "data/geneactiv/GENEAcore_One_page_bin_file.bin");
        QCOMPARE(test::readAllSamples(one).samples.size(), std::size_t(300));
    }

    void geneactivRefusals() {
        ACCELCAL_SHARED_FILE(shortHeader, "data/geneactiv/GENEAcore_Short_header.bin");
        EXPECT_ERROR(shortHeader, "the header is cut short");
        ACCELCAL_SHARED_FILE(zero, "data/geneactiv/GENEAcore_Zero_data_pages.bin");
        EXPECT_ERROR(zero, "no data pages");
        ACCELCAL_SHARED_FILE(band, "data/geneactiv/GENEAcore_Not_a_GENEActiv_bin_file.bin");
        EXPECT_ERROR(band, "the device type is 'Activinsights Band', not GENEActiv");
        ACCELCAL_SHARED_FILE(genea, "data/geneactiv/NOT_GENEActiv_old_genea_testfile.bin");
        EXPECT_ERROR(genea, "an old Unilever GENEA file");
    }

    // ---- ActiGraph .gt3x and ActiLife CSV ---------------------------------------------
    void gt3xAsGgirReadsIt() {
        ACCELCAL_SHARED_FILE(path, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        QCOMPARE(detectFormat(path).name, std::string("gt3x"));
        ReadOptions noFill;
        noFill.fillIdleSleep = false;  // GGIR reads through read.gt3x without imputation
        const test::Recording r = test::readAllSamples(path, noFill);
        QCOMPARE(r.samples.size(), std::size_t(17640));
        QCOMPARE(std::round(sumXyz(r.samples) * 100) / 100, 2732.35);  // needs half-away rounding
        QCOMPARE(r.info.serial, std::string("MOS2E39180594"));
        QCOMPARE(r.info.nominalRateHz, 30.0);
        QCOMPARE(r.samples.x[0], 0.004f);
        QCOMPARE(r.samples.y[1], -0.004f);
        QCOMPARE(r.samples.z[0], -0.957f);
        QVERIFY(std::fabs(r.samples.timeS[1] - naive(2020, 8, 26, 10, 9, 1.0 / 30)) < 1e-6);
        QCOMPARE(r.info.metadata.at("Battery Voltage"), std::string("4,03"));
        // With idle sleep filled as ActiLife does: 1180 more seconds, reported.
        const test::Recording filled = test::readAllSamples(path);
        QCOMPARE(filled.samples.size(), std::size_t(17640 + 1180 * 30));
        QVERIFY(hasNote(filled.info, "idle-sleep periods) were filled with the last sample"));
    }

    void gt3xEqualsItsActiLifeExport_data() {
        QTest::addColumn<QString>("gt3x");
        QTest::addColumn<QString>("csv");
        QTest::addColumn<int>("rows");  // compared rows (the CSV may cover a part)
        QTest::newRow("read.gt3x 100 Hz, idle sleep and USB")
            << "data/gt3x/readgt3x_TAS1H30182785_2019-09-17.gt3x"
            << "data/actigraph_csv/readgt3x_TAS1H30182785_2019-09-17.csv.gz" << 215300;
        QTest::newRow("pygt3x NHANES v1") << "data/gt3x/pygt3x_neo_v1.gt3x"
                                          << "data/actigraph_csv/pygt3x_neo.csv" << 18004;
        QTest::newRow("AGread 90 Hz") << "data/gt3x/AGread_example_imu.gt3x"
                                      << "data/actigraph_csv/AGread_exampleRAW.csv" << 10800;
    }
    void gt3xEqualsItsActiLifeExport() {
        QFETCH(QString, gt3x);
        QFETCH(QString, csv);
        QFETCH(int, rows);
        ACCELCAL_SHARED_FILE(a, gt3x.toStdString());
        ACCELCAL_SHARED_FILE(b, csv.toStdString());
        QCOMPARE(detectFormat(b).name, std::string("actilife-csv"));
        const test::Recording g = test::readAllSamples(a);
        const test::Recording c = test::readAllSamples(b);
        QCOMPARE(c.samples.size(), std::size_t(rows));
        QVERIFY(g.samples.size() >= std::size_t(rows));
        for (int i = 0; i < rows; ++i) {
            if (g.samples.x[i] != c.samples.x[i] || g.samples.y[i] != c.samples.y[i] ||
                g.samples.z[i] != c.samples.z[i] ||
                std::fabs(g.samples.timeS[i] - c.samples.timeS[i]) > 1e-6)
                QFAIL(qPrintable(QString("sample %1 differs").arg(i)));
        }
        QCOMPARE(g.info.serial, c.info.serial);
    }

    void sameCalibrationWhateverTheFormat() {
        ACCELCAL_SHARED_FILE(a, "data/gt3x/readgt3x_TAS1H30182785_2019-09-17.gt3x");
        ACCELCAL_SHARED_FILE(b, "data/actigraph_csv/readgt3x_TAS1H30182785_2019-09-17.csv.gz");
        const FileCalibration x = calibrateFile(a, PipelineOptions{});
        const FileCalibration y = calibrateFile(b, PipelineOptions{});
        QCOMPARE(x.features.windows.size(), y.features.windows.size());
        QCOMPARE(x.still.windows, y.still.windows);
        QCOMPARE(x.result.errorBeforeMg, y.result.errorBeforeMg);
        QCOMPARE(x.result.accepted, y.result.accepted);
        QCOMPARE(x.result.findings, y.result.findings);
    }

    void gt3xPygt3xMeansAndIdleSleep() {
        ACCELCAL_SHARED_FILE(neo, "data/gt3x/pygt3x_neo_v1.gt3x");
        const test::Recording r = test::readAllSamples(neo);
        const std::size_t n = r.samples.size();
        auto mean = [&](const std::vector<float>& v) {
            return std::accumulate(v.begin(), v.end(), 0.0) / double(n);
        };
        // pygt3x compares with pytest.approx (relative 1e-6); samples are float32 here.
        QVERIFY(std::fabs(mean(r.samples.x) / -0.06401060875361138 - 1) < 1e-6);
        QVERIFY(std::fabs(mean(r.samples.y) / 0.06239357920462348 - 1) < 1e-6);
        QVERIFY(std::fabs(mean(r.samples.z) / -0.6772473339257817 - 1) < 1e-6);
        QCOMPARE(r.info.metadata.at("container"), std::string("activity.bin (NHANES format)"));
        // pygt3x: during idle sleep (15:58:57 to 15:59:34) the last sample repeats, 30 a second.
        ACCELCAL_SHARED_FILE(ism, "data/gt3x/pygt3x_ISM_Enabled.gt3x");
        const test::Recording s = test::readAllSamples(ism);
        const double from = naive(2021, 3, 19, 15, 58, 57), to = naive(2021, 3, 19, 15, 59, 35);
        std::size_t inSleep = 0;
        for (std::size_t i = 0; i < s.samples.size(); ++i) {
            if (s.samples.timeS[i] < from || s.samples.timeS[i] >= to) continue;
            ++inSleep;
            QCOMPARE(s.samples.z[i], static_cast<float>(std::round(266 / 256.0 * 1000) / 1000));
        }
        QCOMPARE(inSleep, std::size_t(38 * 30));
    }

    void nhanesPaddingIsDropped() {
        ACCELCAL_SHARED_FILE(path, "data/gt3x/nhanes_sample_v1.gt3x");
        const test::Recording r = test::readAllSamples(path);
        QVERIFY(std::fabs(r.samples.timeS.back() - r.samples.timeS.front() - 84.5) <
                0.1);  // ~85 s of data
        QVERIFY(hasNote(r.info, "trailing all-zero samples (padding) were dropped"));
    }

    void gt3xCalibrationCandidateAndShaker() {
        ACCELCAL_SHARED_FILE(good, "data/gt3x/skdh_gt3x_sample.gt3x");
        const FileCalibration c = calibrateFile(good, PipelineOptions{});
        qInfo(
            "skdh_gt3x_sample: %zu still windows, %.2f -> %.2f mg (an independent fit: 15.3 -> "
            "4.1)",
            c.result.stillWindows, c.result.errorBeforeMg, c.result.errorAfterMg);
        QVERIFY(c.result.gates.populated);
        QVERIFY(c.result.errorAfterMg < 0.4 * c.result.errorBeforeMg);
        // The fit reads well on its 34 windows, but they hold 13 orientations of a few
        // windows each, and the calibration hangs on single postures: refused, and
        // rightly so. Real refits without one orientation at a time (no linearisation)
        // move the correction by over 20 mg somewhere on the sphere.
        QVERIFY(!c.result.accepted);
        QCOMPARE(c.result.distinctOrientations, std::size_t(13));
        QVERIFY(hasFinding(c.result.findings, finding::kUncertaintyTooHigh));
        const double moved = test::leaveOneOrientationOutMg(gatherStillPoints(c.features, c.still),
                                                            c.result, c.options.calibration);
        qInfo(
            "  its calibration uncertainty: %.1f mg; one orientation left out moves it by up to "
            "%.1f mg",
            c.result.calibrationUncertaintyMg, moved);
        QVERIFY(moved > 20);
        QVERIFY(c.result.calibrationUncertaintyMg > moved);
        ACCELCAL_SHARED_FILE(shaker, "data/gt3x/spades_MOS2A45130451_shaker.gt3x");
        const FileCalibration s = calibrateFile(shaker, PipelineOptions{});
        QVERIFY(!s.result.accepted);
        QVERIFY(!s.result.gates.populated);
    }

    void gt3xDamagedArchives() {
        ACCELCAL_SHARED_FILE(path, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        EXPECT_ERROR(copyTruncated(path, "cut.gt3x", 40000), "not a readable .gt3x");
        // A zip with info.txt but no samples.
        const std::string noLog = dir_.filePath("no-log.gt3x").toStdString();
        int error = 0;
        zip_t* z = zip_open(noLog.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
        const char info[] = "Serial Number: MOS0\r\nSample Rate: 30\r\n";
        zip_source_t* src = zip_source_buffer(z, info, sizeof info - 1, 0);
        zip_file_add(z, "info.txt", src, 0);
        zip_close(z);
        EXPECT_ERROR(noLog, "neither log.bin nor activity.bin");
    }

    void actilifeCsvVariantsAndCountFiles() {
        ACCELCAL_SHARED_FILE(imu, "data/actigraph_csv/AGread_example-IMU.csv");
        const test::Recording a = test::readAllSamples(imu);
        QCOMPARE(a.info.format, std::string("actilife-csv"));
        QCOMPARE(a.info.nominalRateHz, 100.0);
        QVERIFY(a.info.hasTemperature);
        QCOMPARE(a.samples.size(), std::size_t(2300));
        QVERIFY(std::fabs(a.samples.x[0] - 0.012695) <
                1e-6);  // Timestamp column first, gyro ignored
        QVERIFY(std::fabs(a.samples.timeS[1] - naive(2019, 2, 14, 8, 58, 0.01)) < 1e-6);
        ACCELCAL_SHARED_FILE(trailing, "data/actigraph_csv/AGread_TestID_LeftWrist_RAW.csv");
        const test::Recording b = test::readAllSamples(trailing);  // trailing commas in the header
        QCOMPARE(b.samples.size(), std::size_t(5 * 60 * 80));
        QVERIFY(std::fabs(b.samples.timeS[0] - naive(2015, 11, 12, 15, 45, 0)) < 1e-6);
        ACCELCAL_SHARED_FILE(precise, "data/actigraph_csv/pygt3x_WRIST_rawCalibrated_032Hz.csv");
        const test::Recording c = test::readAllSamples(precise);  // 18 decimals, 32 Hz
        QCOMPARE(c.samples.size(), std::size_t(1920));
        QCOMPARE(c.samples.x[0], 1.234432211285849013f);
        ACCELCAL_SHARED_FILE(
            counts, "data/actigraph_csv/NOT_RAW_epochcounts_ActiGraph13_timestamps_headers.csv");
        EXPECT_ERROR(counts, "an ActiLife count (epoch) file");
    }

    // The declared date format can be wrong (docs/formats.md 4): a field above 12 decides.
    void actilifeDeclaredDateFormatIsChecked() {
        const std::string path = dir_.filePath("dates.csv").toStdString();
        std::string text =
            "------------ Data File Created By ActiGraph GT3X+ ActiLife v6.11.9 Firmware v1.7.2 "
            "date format dd/MM/yyyy at 30 Hz  Filter Normal -----------\n"
            "Serial Number: TAS1D48140206\nStart Time 15:00:00\nStart Date 09-19-2017\n"
            "Epoch Period (hh:mm:ss) 00:00:00\nDownload Time 15:29:44\nDownload Date 09-19-2017\n"
            "Current Memory Address: 0\nCurrent Battery Voltage: 3.85     Mode = 12\n"
            "--------------------------------------------------\n";
        for (int i = 0; i < 90; ++i)
            text += "0.01,0.02,0.99\n";
        test::writeText(path, text);
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(r.samples.size(), std::size_t(90));
        QVERIFY(std::fabs(r.samples.timeS[0] - naive(2017, 9, 19, 15, 0, 0)) < 1e-6);
        QVERIFY(std::fabs(r.samples.timeS[30] - naive(2017, 9, 19, 15, 0, 1)) < 1e-6);
    }

    // Every file in ../shared/data: it reads, in time order, at a plausible rate, with
    // the sample count its structure implies; or it is refused with a clear error.
    void everySharedFile() {
        const std::string root = test::sharedDir();
        if (root.empty()) QSKIP("needs ../shared (set ACCELCAL_SHARED_DIR)");
        const std::map<std::string, std::size_t> counts = {
            {"GENEAcore_100650Hz_file.bin", 154 * 300},
            {"GENEAcore_20Hz_file.bin", 7 * 300},
            {"GENEAcore_667Hz.bin", 14 * 300},
            {"pygt3x_ISM_Disabled.gt3x", 300 * 30},
            {"GGIR_ax3_testfile_unix_timestamps.csv", 210},
        };
        const std::map<std::string, std::string> refusals = {
            {"GENEAcore_Short_header.bin", "cut short"},
            {"GENEAcore_Zero_data_pages.bin", "no data pages"},
            {"GENEAcore_Not_a_GENEActiv_bin_file.bin", "Activinsights Band"},
            {"NOT_GENEActiv_old_genea_testfile.bin", "old Unilever GENEA"},
            {"NOT_RAW_epochcounts_ActiGraph13_timestamps_headers.csv", "count (epoch) file"},
        };
        int files = 0;
        QDirIterator it(QString::fromStdString(root + "/data"), QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString file = it.next();
            if (file.endsWith(".md")) continue;
            ++files;
            const std::string name = QFileInfo(file).fileName().toStdString();
            if (refusals.count(name)) {
                const std::string message = test::readError(file.toStdString());
                QVERIFY2(message.find(refusals.at(name)) != std::string::npos, message.c_str());
                continue;
            }
            const test::Recording r = test::readAllSamples(file.toStdString());
            QVERIFY2(r.samples.size() > 100, name.c_str());
            QVERIFY2(r.info.nominalRateHz >= 10 && r.info.nominalRateHz <= 200, name.c_str());
            QVERIFY2(std::is_sorted(r.samples.timeS.begin(), r.samples.timeS.end()), name.c_str());
            if (counts.count(name)) QCOMPARE(r.samples.size(), counts.at(name));
        }
        QCOMPARE(files, 37);  // every recording in shared/data (PROVENANCE.md)
    }

    void unknownFormats() {
        const std::string zeros = dir_.filePath("zeros.bin").toStdString();
        QFile f(QString::fromStdString(zeros));
        f.open(QIODevice::WriteOnly);
        f.write(QByteArray(4096, '\0'));
        f.close();
        EXPECT_ERROR(zeros, "not a recording accelcal knows");
    }
};

QTEST_APPLESS_MAIN(DeviceReadersTest)
#include "test_device_readers.moc"
