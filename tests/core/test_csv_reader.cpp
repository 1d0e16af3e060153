// SPDX-License-Identifier: GPL-3.0-or-later
// The plain CSV reader: every variant the issue lists, the real GGIR test files, and
// bad input with a clear error each.
#include <QtTest>

#include <unistd.h>
#include <zlib.h>

#include <cmath>

#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/features.h"
#include "accelcal/readers.h"
#include "test_support.h"

using namespace accelcal;

namespace {

using Read = test::Recording;

Read readAll(const std::string& path, const ReadOptions& options = {}) {
    Read r = test::readAllSamples(path, options);
    return r;
}

// Rows of a still sensor lying flat, 10 Hz from 1551178506 s.
std::string rows(int n, const char* sep = ",", bool withTemp = false, double scale = 1.0) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%.2f%s%.4f%s%.4f%s%.4f", 1551178506.0 + i * 0.1, sep,
                      0.01 * scale, sep, -0.02 * scale, sep, (0.99 + 0.001 * (i % 3)) * scale);
        s += buf;
        if (withTemp) s += std::string(sep) + "25.5";
        s += "\n";
    }
    return s;
}

std::string expectError(const std::string& path, const ReadOptions& options = {}) {
    return test::readError(path, options);
}

}  // namespace

class CsvReaderTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) { return dir_.filePath(name).toStdString(); }

private slots:
    void headerlessUnixSeconds() {
        const std::string p = file("plain.csv");
        test::writeText(p, rows(50));
        const Read r = readAll(p);
        QCOMPARE(r.samples.size(), std::size_t(50));
        QCOMPARE(r.info.format, std::string("csv"));
        QCOMPARE(r.info.timeFormat, TimeFormat::UnixSeconds);
        QCOMPARE(r.info.timeDecimals, 2);
        QCOMPARE(r.info.timeZone, std::string("UTC"));
        QVERIFY(std::fabs(r.info.nominalRateHz - 10) < 1e-6);
        QCOMPARE(r.samples.timeS[0], 1551178506.0);
        QCOMPARE(r.samples.x[0], 0.01f);
        QCOMPARE(r.samples.z[1], 0.991f);
        QVERIFY(!r.info.hasTemperature);
        QCOMPARE(r.info.units, std::string("g"));
    }

    void headerNamesInAnyOrder() {
        const std::string p = file("named.csv");
        test::writeText(
            p,
            "Temperature (C),Accelerometer Z,Accelerometer Y,Accelerometer X,Timestamp\n"
            "25.5,0.99,-0.02,0.01,2019-12-23T21:04:06.690Z\n"
            "25.6,0.98,-0.03,0.02,2019-12-23T21:04:06.700Z\n"
            "25.7,0.97,-0.04,0.03,2019-12-23T21:04:06.710Z\n");
        const Read r = readAll(p);
        QCOMPARE(r.samples.size(), std::size_t(3));
        QCOMPARE(r.samples.x[2], 0.03f);
        QCOMPARE(r.samples.z[0], 0.99f);
        QVERIFY(r.info.hasTemperature);
        QCOMPARE(r.samples.temperatureC[1], 25.6f);
        QCOMPARE(r.info.timeFormat, TimeFormat::IsoDateTime);
        QCOMPARE(r.info.timeZone, std::string("UTC"));
        QCOMPARE(r.info.timeDecimals, 3);
        QVERIFY(std::fabs(r.samples.timeS[0] - 1577135046.690) < 1e-6);
        QVERIFY(std::fabs(r.info.nominalRateHz - 100) < 1e-3);
    }

    void shortNamesGyroIgnoredAndZones() {
        const std::string p = file("short.csv");
        test::writeText(p,
                        "time;gx;gy;gz;ax;ay;az\n"
                        "2020-01-01 10:00:00.00+01:00;5;5;5;0,5;0,5;0,7\n"
                        "2020-01-01 10:00:00.50+01:00;5;5;5;0,5;0,5;0,7\n"
                        "2020-01-01 10:00:01.00+01:00;5;5;5;0,5;0,5;0,7\n");
        const Read r = readAll(p);
        QCOMPARE(r.samples.size(), std::size_t(3));
        QCOMPARE(r.samples.x[0], 0.5f);  // decimal comma, ';' delimiter, gyro columns skipped
        QCOMPARE(r.samples.z[0], 0.7f);
        QCOMPARE(r.info.timeZone, std::string("+01:00"));
        QCOMPARE(r.samples.timeS[0],
                 double(daysFromCivil(2020, 1, 1)) * 86400 + 9 * 3600);  // 10:00+01 = 09:00 UTC
        QVERIFY(std::fabs(r.info.nominalRateHz - 2) < 1e-9);
    }

    void localIsoTimeHasUnknownZone() {
        const std::string p = file("local.csv");
        test::writeText(
            p,
            "2019-12-23 21:04:06.690\t0.1\t0.2\t0.97\n2019-12-23 21:04:06.700\t0.1\t0.2\t0.97\n");
        const Read r = readAll(p);
        QCOMPARE(r.info.timeZone, std::string("local time, zone unknown"));
        QCOMPARE(r.samples.size(), std::size_t(2));
        QCOMPARE(r.info.metadata.at("delimiter"), std::string("tab"));
    }

    void millisecondsAndElapsedSeconds() {
        const std::string ms = file("ms.csv");
        test::writeText(ms, "1551178506000,0,0,1\n1551178506040,0,0,1\n1551178506080,0,0,1\n");
        const Read a = readAll(ms);
        QCOMPARE(a.info.timeFormat, TimeFormat::UnixMilliseconds);
        QVERIFY(std::fabs(a.samples.timeS[1] - 1551178506.04) < 1e-6);
        QVERIFY(std::fabs(a.info.nominalRateHz - 25) < 1e-3);
        const std::string el = file("elapsed.csv");
        test::writeText(el, "t,x,y,z\n0.00,0,0,1\n0.01,0,0,1\n0.02,0,0,1\n");
        const Read b = readAll(el);
        QCOMPARE(b.info.timeFormat, TimeFormat::ElapsedSeconds);
        QVERIFY(std::fabs(b.info.nominalRateHz - 100) < 1e-6);
    }

    void positionsGivenByTheUser() {
        const std::string p = file("positions.csv");
        test::writeText(p, "a,b,c,d,e\n1551178506.0,9,0.1,0.2,0.97\n1551178506.1,9,0.1,0.2,0.97\n");
        QVERIFY(expectError(p).find("no x, y and z columns") != std::string::npos);
        ReadOptions o;
        o.columns.time = 0;
        o.columns.x = 2;
        o.columns.y = 3;
        o.columns.z = 4;
        o.columns.temperature = 1;
        const Read r = readAll(p, o);
        QCOMPARE(r.samples.y[0], 0.2f);
        QCOMPARE(r.samples.temperatureC[0], 9.0f);
    }

    void noTimeColumnNeedsARate() {
        const std::string p = file("xyz.csv");
        test::writeText(p, "0.1,0.2,0.97\n0.1,0.2,0.97\n0.1,0.2,0.97\n");
        QVERIFY(expectError(p).find("give the rate") != std::string::npos);
        ReadOptions o;
        o.rateHz = 50;
        o.startS = 1000;
        const Read r = readAll(p, o);
        QCOMPARE(r.info.timeFormat, TimeFormat::Generated);
        QCOMPARE(r.samples.timeS[2], 1000.04);
        QCOMPARE(r.info.nominalRateHz, 50.0);
    }

    void unitsFromTheMedianMagnitude() {
        const std::string p = file("ms2.csv");
        test::writeText(p, rows(30, ",", false, 9.80665));
        const Read r = readAll(p);
        QCOMPARE(r.info.units, std::string("m/s² (converted to g)"));
        QVERIFY(std::fabs(r.samples.z[0] - 0.99f) < 1e-4);
        // Overridden: the same file taken as g gives the raw numbers.
        ReadOptions o;
        o.units = Units::G;
        QVERIFY(std::fabs(readAll(p, o).samples.z[0] - 0.99 * 9.80665) < 1e-4);
        // Raw counts: neither g nor m/s², a clear error.
        const std::string counts = file("counts.csv");
        test::writeText(counts, rows(30, ",", false, 341));
        QVERIFY(expectError(counts).find("cannot tell the units") != std::string::npos);
    }

    void gzipIsReadDirectly() {
        const std::string p = file("packed.csv.gz");
        const std::string text = "time,x,y,z,temperature\n" + rows(2000, ",", true);
        gzFile gz = gzopen(p.c_str(), "wb");
        gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
        gzclose(gz);
        const Read r = readAll(p);
        QCOMPARE(r.samples.size(), std::size_t(2000));
        QVERIFY(r.info.hasTemperature);
        QCOMPARE(r.samples.temperatureC[1999], 25.5f);
    }

    void crlfBomBlankLinesAndTrailingDelimiters() {
        const std::string p = file("windows.csv");
        test::writeText(p,
                        "\xEF\xBB\xBFtime,x,y,z,\r\n1551178506.00,0.1,0.2,0.97,\r\n\r\n1551178506."
                        "10,0.1,0.2,0.97,\r\n"
                        "1551178506.20,0.1,0.2,0.97,\r\n");
        const Read r = readAll(p);
        QCOMPARE(r.samples.size(), std::size_t(3));
        QCOMPARE(r.samples.z[2], 0.97f);
    }

    void gapsAreFoundAndReported() {
        const std::string p = file("gap.csv");
        std::string text;
        for (int i = 0; i < 3000; ++i) {
            const double t = 1551178506.0 + i * 0.1 + (i >= 1500 ? 60.0 : 0.0);  // a 60 s gap
            char buf[96];
            std::snprintf(buf, sizeof buf, "%.2f,0.01,-0.02,0.99\n", t);
            text += buf;
        }
        test::writeText(p, text);
        auto reader = openRecording(p);
        const FeatureSet f = extractFeatures(*reader, FeatureOptions{});
        QCOMPARE(f.timeline.gaps.size(), std::size_t(1));
        QVERIFY(std::fabs(f.timeline.gaps[0].durationS - 60.1) < 1e-6);
        QCOMPARE(f.timeline.samples, std::uint64_t(3000));
        QVERIFY(std::fabs(f.timeline.measuredRateHz - 10) < 1e-6);
    }

    void realGgirExports() {
        ACCELCAL_SHARED_FILE(unix, "data/csv/GGIR_ax3_testfile_unix_timestamps.csv");
        const Read a = readAll(unix);
        QCOMPARE(a.samples.x[0], 0.328125f);
        QCOMPARE(a.samples.y[1], -0.359375f);
        QCOMPARE(a.samples.timeS[1], 1551178506.01);
        QVERIFY(std::fabs(a.info.nominalRateHz - 100) < 0.5);
        QCOMPARE(a.info.timeDecimals, 4);
        ACCELCAL_SHARED_FILE(iso, "data/csv/GGIR_ax6_testfile_formatted_timestamps.csv");
        const Read b = readAll(iso);
        QCOMPARE(b.samples.x[0], 0.007324f);
        QCOMPARE(b.samples.z[1], 0.007813f);  // columns 5-7 (gyro) are not mistaken for z
        QCOMPARE(b.info.timeZone, std::string("local time, zone unknown"));
        QVERIFY(std::fabs(b.info.nominalRateHz - 100) < 1);
    }

    void badInputGetsClearErrors() {
        const std::string empty = file("empty.csv");
        test::writeText(empty, "");
        QVERIFY2(expectError(empty).find("empty") != std::string::npos, expectError(empty).c_str());

        const std::string prose = file("prose.txt");
        test::writeText(prose, "Dear colleague,\nplease find the data attached.\n");
        QVERIFY2(expectError(prose).find("not a recording") != std::string::npos,
                 expectError(prose).c_str());

        const std::string headerOnly = file("header.csv");
        test::writeText(headerOnly, "time,x,y,z\n");
        QVERIFY2(expectError(headerOnly).find("no data") != std::string::npos,
                 expectError(headerOnly).c_str());

        const std::string nan = file("nan.csv");
        test::writeText(nan,
                        rows(10) + "1551178507.00,NaN,0.1,0.9\n" + "1551178507.10,0.1,0.1,0.9\n");
        const std::string nanError = expectError(nan);
        QVERIFY2(nanError.find("line 11") != std::string::npos &&
                     nanError.find("NaN") != std::string::npos,
                 nanError.c_str());

        const std::string backwards = file("backwards.csv");
        test::writeText(backwards, rows(10) + "1551178500.00,0.1,0.1,0.9\n");
        const std::string backError = expectError(backwards);
        QVERIFY2(backError.find("line 11") != std::string::npos &&
                     backError.find("time goes backwards") != std::string::npos,
                 backError.c_str());

        const std::string word = file("word.csv");
        test::writeText(word, rows(5) + "1551178507.00,0.1,oops,0.9\n");
        const std::string wordError = expectError(word);
        QVERIFY2(wordError.find("line 6") != std::string::npos &&
                     wordError.find("'oops' is not a number") != std::string::npos,
                 wordError.c_str());

        const std::string shortRow = file("short-row.csv");
        test::writeText(shortRow, rows(5) + "1551178507.00,0.1\n");
        QVERIFY2(expectError(shortRow).find("columns") != std::string::npos,
                 expectError(shortRow).c_str());

        QVERIFY(expectError(file("missing.csv")).find("no such file") != std::string::npos);
        QVERIFY(expectError(dir_.path().toStdString()).find("folder") != std::string::npos);
        // Every message names the file.
        QVERIFY(expectError(nan).find(nan) == 0);
    }

    void unreadableFile() {
        if (::geteuid() == 0) QSKIP("root reads any file; permissions cannot be tested");
        const std::string p = file("locked.csv");
        test::writeText(p, rows(5));
        QFile::setPermissions(QString::fromStdString(p), QFileDevice::Permissions());
        QVERIFY(expectError(p).find("may read") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(CsvReaderTest)
#include "test_csv_reader.moc"
