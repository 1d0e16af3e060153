// SPDX-License-Identifier: GPL-3.0-or-later
// CSV as the exporters researchers use write it. Each test writes a file in one
// exporter's documented layout from a real recording in ../shared/data and reads it back
// to the same samples as its source (or checks the refusal's message):
//   * ActiLife's raw export (pygt3x_neo.csv, ActiLife 6.13.4) rewritten as gt3x2csv
//     writes it (two more "Key: value" lines), with a Timestamp column in the declared
//     date order (right and wrong), with Axis1..3 names, as an excerpt;
//   * GENEActiv's PC software CSV (100-line header, "yyyy-MM-dd HH:mm:ss:SSS" times) from
//     a real .bin, in the layout of its manual and of omconvert's -csv-format:ga;
//   * omconvert's -csv-format:accel and cwa-convert's -t:excel from a real .cwa;
//   * biobank's --rawOutput and actipy's CSV from the same .cwa.
// How faithful each is: docs/formats.md, "CSV exporters".
#include <QtTest>

#include <cmath>
#include <functional>

#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/formats.h"
#include "accelcal/readers.h"
#include "test_support.h"

using namespace accelcal;

namespace {

QByteArray fileBytes(const std::string& path) {
    QFile f(QString::fromStdString(path));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The lines of a text, without their line ends.
std::vector<std::string> linesOf(const QByteArray& bytes) {
    std::vector<std::string> lines;
    for (QByteArray line : bytes.split('\n')) {
        if (line.endsWith('\r')) line.chop(1);
        lines.push_back(line.toStdString());
    }
    if (!lines.empty() && lines.back().empty()) lines.pop_back();
    return lines;
}

std::string joined(const std::vector<std::string>& lines, const char* end = "\r\n") {
    std::string text;
    for (const std::string& l : lines)
        text += l + end;
    return text;
}

// A time as ActiLife writes it in the declared order: "12/20/2021 11:55:00.033" (padded)
// or "12/20/2021 11:55:00.033" without leading zeros on month, day and hour.
std::string actilifeTime(double seconds, DateOrder order, bool padded) {
    const std::string iso = formatIsoDateTime(seconds, 3);  // yyyy-MM-dd hh:mm:ss.fff
    const int year = std::stoi(iso.substr(0, 4)), month = std::stoi(iso.substr(5, 2)),
              day = std::stoi(iso.substr(8, 2)), hour = std::stoi(iso.substr(11, 2));
    char text[64];
    const int first = order == DateOrder::MonthDayYear ? month : day,
              second = order == DateOrder::MonthDayYear ? day : month;
    std::snprintf(text, sizeof text, padded ? "%02d/%02d/%04d %02d%s" : "%d/%d/%04d %d%s", first,
                  second, year, hour, iso.substr(13).c_str());
    return text;
}

// The worst |a - b| over the samples; the counts must match.
double worstDifference(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return INFINITY;
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::fabs(double(a[i]) - b[i]));
    return worst;
}
double worstDifference(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return INFINITY;
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::fabs(a[i] - b[i]));
    return worst;
}

bool hasNote(const RecordingInfo& info, const std::string& part) {
    for (const std::string& n : info.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

class ExporterCsvTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) { return dir_.filePath(name).toStdString(); }

    // pygt3x's neo.csv: ActiLife 6.13.4's raw export of a GT3X+ at 30 Hz, 10 minutes,
    // "date format M/d/yyyy", Start Date 12/20/2021 (a day above 12: the order shows).
    struct ActiLifeSource {
        std::vector<std::string> header, data;  // the 10 header lines; the rows after the names
        test::Recording read;
    };
    ActiLifeSource actilife(const std::string& path) {
        ActiLifeSource s;
        const std::vector<std::string> lines = linesOf(fileBytes(path));
        s.header.assign(lines.begin(), lines.begin() + 10);
        s.data.assign(lines.begin() + 11, lines.end());
        s.read = test::readAllSamples(path);
        return s;
    }
    // Writes the rows with a time column in front: "<time>,x,y,z".
    static std::vector<std::string> timestamped(const ActiLifeSource& s,
                                                const std::function<std::string(double)>& time,
                                                double startS) {
        std::vector<std::string> rows;
        for (std::size_t i = 0; i < s.data.size(); ++i)
            rows.push_back(time(startS + static_cast<double>(i) / 30) + "," + s.data[i]);
        return rows;
    }
    static void sameSamples(const test::Recording& a, const test::Recording& b) {
        QCOMPARE(a.samples.size(), b.samples.size());
        QVERIFY(a.samples.x == b.samples.x && a.samples.y == b.samples.y &&
                a.samples.z == b.samples.z);
    }

private slots:
    // gt3x2csv 0.5.0 writes ActiLife's 10 lines and then "Idle Sleep Mode:" and "Sample
    // Rate:" lines: the header's end is found from its content, not counted.
    void gt3x2csvsTwelveLineHeaderReads() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        const ActiLifeSource s = actilife(source);
        std::vector<std::string> lines = s.header;
        lines[0] =
            "------------ Data File Created By ActiGraph GT3X+ gt3x2csv 0.5.0 Firmware v2.5.0 "
            "date format M/d/yyyy at 30 Hz  Filter Normal -----------";
        lines.push_back("Idle Sleep Mode: Disabled");
        lines.push_back("Sample Rate: 30");
        lines.push_back("Accelerometer X,Accelerometer Y,Accelerometer Z");
        lines.insert(lines.end(), s.data.begin(), s.data.end());
        const std::string path = file("gt3x2csv.csv");
        test::writeText(path, joined(lines, "\n"));
        QCOMPARE(detectFormat(path).name, std::string("actilife-csv"));
        const test::Recording r = test::readAllSamples(path);
        sameSamples(r, s.read);
        QVERIFY(r.samples.timeS == s.read.samples.timeS);  // from the same Start Date/Time
        QCOMPARE(r.info.metadata.at("Idle Sleep Mode"), std::string("Disabled"));

        // The same two lines inside the rules, and no column names: the same samples.
        lines = s.header;
        lines.insert(lines.begin() + 9, {"Idle Sleep Mode: Disabled", "Sample Rate: 30"});
        lines.insert(lines.end(), s.data.begin(), s.data.end());
        test::writeText(path, joined(lines));
        sameSamples(test::readAllSamples(path), s.read);

        // A 'Sample Rate' line that contradicts line 1: refused, naming both.
        lines[10] = "Sample Rate: 40";
        test::writeText(path, joined(lines));
        const std::string error = test::readError(path);
        QVERIFY2(error.find("30 Hz") != std::string::npos &&
                     error.find("'Sample Rate' line says 40") != std::string::npos,
                 error.c_str());
        // A header with no table after it names that, not a delimiter.
        test::writeText(path, joined(std::vector<std::string>(s.header.begin(), s.header.end())));
        const std::string cut = test::readError(path);
        QVERIFY2(cut.find("the ActiLife header has no end") != std::string::npos, cut.c_str());
    }

    // ActiLife's timestamped raw export: "Timestamp,Accelerometer X,..." with times in
    // the header's declared date order, padded or not.
    void actilifeTimestampsInTheDeclaredOrder() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        const ActiLifeSource s = actilife(source);
        const double startS = s.read.samples.timeS.front();
        for (const bool padded : {false, true}) {
            std::vector<std::string> lines = s.header;
            lines.push_back("Timestamp,Accelerometer X,Accelerometer Y,Accelerometer Z");
            const auto rows = timestamped(
                s, [&](double t) { return actilifeTime(t, DateOrder::MonthDayYear, padded); },
                startS);
            lines.insert(lines.end(), rows.begin(), rows.end());
            const std::string path = file("timestamped.csv");
            test::writeText(path, joined(lines));
            const test::Recording r = test::readAllSamples(path);
            sameSamples(r, s.read);
            QCOMPARE(r.info.timeFormat, TimeFormat::IsoDateTime);
            // The written times have milliseconds: within half of one of the source's.
            QVERIFY2(worstDifference(r.samples.timeS, s.read.samples.timeS) <= 0.0005 + 1e-9,
                     qPrintable(
                         QString::number(worstDifference(r.samples.timeS, s.read.samples.timeS))));
            QCOMPARE(r.info.nominalRateHz, 30.0);
            QVERIFY(r.info.notes.empty() || !hasNote(r.info, "declares"));
        }
    }

    // ActiLife sometimes declares the wrong order. The header's start date (12/20/2021)
    // settles it, and the Timestamp column is read in the order it settled, with notes.
    // Where nothing settles it (6/5/2021), the declared order is the one used.
    void aWronglyDeclaredOrderIsSettledByTheDates() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        const ActiLifeSource s = actilife(source);
        const double startS = s.read.samples.timeS.front();
        std::vector<std::string> lines = s.header;
        lines[0].replace(lines[0].find("M/d/yyyy"), 8, "dd/MM/yyyy");
        lines.push_back("Timestamp,Accelerometer X,Accelerometer Y,Accelerometer Z");
        auto rows = timestamped(
            s, [](double t) { return actilifeTime(t, DateOrder::MonthDayYear, false); }, startS);
        lines.insert(lines.end(), rows.begin(), rows.end());
        const std::string path = file("wrong-order.csv");
        test::writeText(path, joined(lines));
        test::Recording r = test::readAllSamples(path);
        sameSamples(r, s.read);
        QVERIFY(worstDifference(r.samples.timeS, s.read.samples.timeS) <= 0.0005 + 1e-9);
        QVERIFY2(hasNote(r.info, "start date '12/20/2021' is M/d/yyyy"),
                 r.info.notes.empty() ? "no notes" : r.info.notes.front().c_str());

        // Day first, declared day first: 20/12/2021 reads as the same times.
        lines.resize(11);
        rows = timestamped(
            s, [](double t) { return actilifeTime(t, DateOrder::DayMonthYear, true); }, startS);
        lines[3] = "Start Date 20/12/2021";
        lines.insert(lines.end(), rows.begin(), rows.end());
        test::writeText(path, joined(lines));
        r = test::readAllSamples(path);
        QVERIFY(worstDifference(r.samples.timeS, s.read.samples.timeS) <= 0.0005 + 1e-9);
        QVERIFY(!hasNote(r.info, "declares"));

        // 6/5/2021 reads both ways: the declared order decides, June or May.
        const double june5 = static_cast<double>(daysFromCivil(2021, 6, 5) * 86400 + 43200);
        for (const DateOrder order : {DateOrder::MonthDayYear, DateOrder::DayMonthYear}) {
            lines = s.header;
            lines[0].replace(lines[0].find("M/d/yyyy"), 8,
                             order == DateOrder::MonthDayYear ? "M/d/yyyy" : "d/M/yyyy");
            lines[2] = "Start Time 12:00:00";
            lines[3] =
                order == DateOrder::MonthDayYear ? "Start Date 6/5/2021" : "Start Date 5/6/2021";
            lines.push_back("Timestamp,Accelerometer X,Accelerometer Y,Accelerometer Z");
            rows = timestamped(
                s, [&](double t) { return actilifeTime(t, order, false); }, june5);
            lines.insert(lines.end(), rows.begin(), rows.end());
            test::writeText(path, joined(lines));
            r = test::readAllSamples(path);
            QVERIFY(std::fabs(r.samples.timeS.front() - june5) < 1e-6);
        }
        // Without a declaration, a date that reads both ways is refused, not guessed.
        const std::string plain = file("ambiguous.csv");
        std::string text = "time,x,y,z\n";
        for (int i = 0; i < 100; ++i)
            text += actilifeTime(june5 + i * 0.04, DateOrder::MonthDayYear, true) + ",0,0,1\n";
        test::writeText(plain, text);
        const std::string error = test::readError(plain);
        QVERIFY2(error.find("read as month/day and as day/month") != std::string::npos,
                 error.c_str());
        // ... and one with a day above 12 is read, with a note that says how.
        text = "time,x,y,z\n";
        const double june14 = june5 + 9 * 86400;
        for (int i = 0; i < 100; ++i)
            text += actilifeTime(june14 + i * 0.04, DateOrder::DayMonthYear, true) + ",0,0,1\n";
        test::writeText(plain, text);
        r = test::readAllSamples(plain);
        QVERIFY(std::fabs(r.samples.timeS.front() - june14) < 1e-6);
        QVERIFY(hasNote(r.info, "read only as d/M/yyyy"));
    }

    // Older ActiLife raw exports name the columns Axis1, Axis2, Axis3: after an
    // ActiLife header they are x, y, z.
    void axisNumberNamesAreXyzAfterAnActiLifeHeader() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        const ActiLifeSource s = actilife(source);
        std::vector<std::string> lines = s.header;
        lines.push_back("Axis1,Axis2,Axis3");
        lines.insert(lines.end(), s.data.begin(), s.data.end());
        const std::string path = file("axis-names.csv");
        test::writeText(path, joined(lines));
        const test::Recording r = test::readAllSamples(path);
        sameSamples(r, s.read);
        QCOMPARE(r.info.metadata.at("column_x"), std::string("Axis1 (column 1)"));
        // Timestamped, too.
        lines = s.header;
        lines.push_back("Timestamp,Axis1,Axis2,Axis3");
        const auto rows = timestamped(
            s, [](double t) { return actilifeTime(t, DateOrder::MonthDayYear, false); },
            s.read.samples.timeS.front());
        lines.insert(lines.end(), rows.begin(), rows.end());
        test::writeText(path, joined(lines));
        sameSamples(test::readAllSamples(path), s.read);
    }

    // An excerpt: the header's Start Time is the recording's, the timestamps start later.
    // The timestamps win, with a note.
    void anExcerptsTimestampsWinOverItsHeaderStart() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        const ActiLifeSource s = actilife(source);
        const double laterS = s.read.samples.timeS.front() + 3600.5;
        std::vector<std::string> lines = s.header;
        lines.push_back("Timestamp,Accelerometer X,Accelerometer Y,Accelerometer Z");
        const auto rows = timestamped(
            s, [](double t) { return actilifeTime(t, DateOrder::MonthDayYear, true); }, laterS);
        lines.insert(lines.end(), rows.begin(), rows.end());
        const std::string path = file("excerpt.csv");
        test::writeText(path, joined(lines));
        const test::Recording r = test::readAllSamples(path);
        sameSamples(r, s.read);
        QVERIFY(std::fabs(r.samples.timeS.front() - laterS) < 1e-6);
        QVERIFY2(hasNote(r.info, "is not the first time in the file"),
                 r.info.notes.empty() ? "no notes" : r.info.notes.front().c_str());
    }

    // GENEActiv's PC software CSV, from a real .bin: the header of its manual (100 lines,
    // "Key,Value") and rows "2014-05-07 13:29:50:430,x,y,z,lux,button,temperature".
    void geneactivsCsvExportReadsAsItsBin() {
        ACCELCAL_SHARED_FILE(source, "data/geneactiv/GENEActiv_testfile.bin");
        const test::Recording bin = test::readAllSamples(source);
        QVERIFY(bin.samples.size() > 1000 && bin.info.hasTemperature);
        std::vector<std::string> lines(100);
        lines[0] = "Device Type,GENEActiv";
        lines[1] = "Device Model,1.1";
        lines[2] = "Device Unique Serial Code," + bin.info.serial;
        lines[3] = "Device Firmware Version,Ver06.17 15June2015";
        lines[4] = "Calibration Date,2015-06-15 00:00:00:000";
        lines[5] = "Application name & version,GENEActiv PC Software 3.2";
        char rate[64];
        std::snprintf(rate, sizeof rate, "Measurement Frequency,%g Hz", bin.info.nominalRateHz);
        lines[10] = rate;
        std::string start = formatIsoDateTime(bin.samples.timeS.front(), 3);
        start[19] = ':';
        lines[11] = "Start Time," + start;
        lines[13] = "Device Location Code,left wrist";
        lines[14] = "Time Zone,GMT +00:00";
        lines[20] = "Subject Code,";
        lines[50] = "Sensor type,MEMS accelerometer";
        lines[51] = "Range,-8 to 8";
        lines[53] = "Units,g";
        lines[80] = "Units,deg. C";
        for (std::size_t i = 0; i < bin.samples.size(); ++i) {
            std::string t = formatIsoDateTime(bin.samples.timeS[i], 3);
            t[19] = ':';  // "Export format uses colon" before the milliseconds
            char row[160];
            std::snprintf(row, sizeof row, "%s,%.4f,%.4f,%.4f,%d,%d,%.1f", t.c_str(),
                          bin.samples.x[i], bin.samples.y[i], bin.samples.z[i], 12, 0,
                          bin.samples.temperatureC[i]);
            lines.push_back(row);
        }
        const std::string path = file("geneactiv-export.csv");
        test::writeText(path, joined(lines));
        QCOMPARE(detectFormat(path).name, std::string("geneactiv-csv"));
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(r.info.format, std::string("geneactiv-csv"));
        QCOMPARE(r.info.serial, bin.info.serial);
        QVERIFY(r.info.hasTemperature);
        QCOMPARE(r.samples.size(), bin.samples.size());
        QVERIFY(worstDifference(r.samples.x, bin.samples.x) <= 5e-5 + 1e-7);  // 4 decimals
        QVERIFY(worstDifference(r.samples.z, bin.samples.z) <= 5e-5 + 1e-7);
        QVERIFY(worstDifference(r.samples.timeS, bin.samples.timeS) <= 0.0005 + 1e-6);
        QVERIFY(worstDifference(r.samples.temperatureC, bin.samples.temperatureC) <= 0.05 + 1e-4);
        QVERIFY(std::fabs(r.info.nominalRateHz - bin.info.nominalRateHz) < 0.01);
        // The header alone (a cut export): refused, saying where the data should be.
        lines.resize(100);
        test::writeText(path, joined(lines));
        const std::string error = test::readError(path);
        QVERIFY2(error.find("do not start within its first 150 lines") != std::string::npos,
                 error.c_str());
    }

    // omconvert -csv-format:accel: "Time,Accel-X (g), Accel-Y (g), Accel-Z (g)" and
    // "YYYY-MM-DD hh:mm:ss.fff,%f,%f,%f"; biobank --rawOutput: "time,x,y,z" with
    // "2014-05-07 13:29:50.430+0100 [Europe/London]" and 3 decimals; actipy: pandas'
    // "time,x,y,z,temperature" with 6 decimals of seconds. All from one real .cwa.
    void omconvertBiobankAndActipyCsvReadAsTheirCwa() {
        ACCELCAL_SHARED_FILE(source, "data/cwa/ax3_testfile.cwa");
        const test::Recording cwa = test::readAllSamples(source);
        QVERIFY(cwa.samples.size() > 1000);
        struct Form {
            const char* name;
            std::string header;
            std::function<std::string(std::size_t)> row;
            double valueTolerance, timeTolerance;
        };
        const SampleChunk& c = cwa.samples;
        auto line = [&](std::size_t i, const std::string& time, const char* format) {
            char row[200];
            std::snprintf(row, sizeof row, format, time.c_str(), c.x[i], c.y[i], c.z[i]);
            return std::string(row);
        };
        const std::vector<Form> forms = {
            {"omconvert-accel.csv", "Time,Accel-X (g), Accel-Y (g), Accel-Z (g)",
             [&](std::size_t i) {
                 return line(i, formatIsoDateTime(c.timeS[i], 3), "%s,%f,%f,%f");
             },
             5e-7 + 1e-7, 0.0005 + 1e-6},
            {"biobank-raw.csv", "time,x,y,z",
             [&](std::size_t i) {
                 return line(i, formatIsoDateTime(c.timeS[i] + 3600, 3) + "+0100 [Europe/London]",
                             "%s,%.3f,%.3f,%.3f");
             },
             5e-4 + 1e-7, 0.0005 + 1e-6},
            {"actipy.csv", "time,x,y,z,temperature",
             [&](std::size_t i) {
                 return line(i, formatIsoDateTime(c.timeS[i], 6), "%s,%.6f,%.6f,%.6f") + ",25.0";
             },
             5e-7 + 1e-7, 1e-6},
        };
        for (const Form& f : forms) {
            std::vector<std::string> lines = {f.header};
            for (std::size_t i = 0; i < c.size(); ++i)
                lines.push_back(f.row(i));
            const std::string path = file(f.name);
            test::writeText(path, joined(lines, "\n"));
            const test::Recording r = test::readAllSamples(path);
            QCOMPARE(r.samples.size(), c.size());
            QVERIFY2(worstDifference(r.samples.y, c.y) <= f.valueTolerance, f.name);
            // biobank's times carry their zone: UTC, as the .cwa's own clock here.
            QVERIFY2(worstDifference(r.samples.timeS, c.timeS) <= f.timeTolerance, f.name);
        }
    }

    // A file GGIR reads with rmc.* options: notes before the table (rmc.firstrow.acc),
    // values in mg (rmc.unit.acc = "mg"). The notes are skipped with a note; mg is read
    // when given (--units mg) and never guessed, since 1000 is also some sensors' counts.
    void ggirsAdHocCsvReadsWithTheOptionsThatSayIt() {
        ACCELCAL_SHARED_FILE(source, "data/csv/GGIR_ax3_testfile_unix_timestamps.csv");
        const test::Recording plain = test::readAllSamples(source);
        const std::vector<std::string> lines = linesOf(fileBytes(source));
        std::vector<std::string> noted = {"Logger: ExampleLogger v2", "Serial number: 12345", "",
                                          "Sample rate: 100 Hz"};
        noted.insert(noted.end(), lines.begin(), lines.end());
        const std::string path = file("ggir-preamble.csv");
        test::writeText(path, joined(noted, "\n"));
        const test::Recording r = test::readAllSamples(path);
        sameSamples(r, plain);
        QVERIFY(r.samples.timeS == plain.samples.timeS);
        QVERIFY(hasNote(r.info, "The first 4 lines are notes before the table"));

        // In mg: x, y, z times 1000.
        std::string mg;
        for (std::size_t i = 0; i < plain.samples.size(); ++i) {
            char row[160];
            std::snprintf(row, sizeof row, "%.4f,%.3f,%.3f,%.3f\n", plain.samples.timeS[i],
                          plain.samples.x[i] * 1000.0, plain.samples.y[i] * 1000.0,
                          plain.samples.z[i] * 1000.0);
            mg += row;
        }
        const std::string mgPath = file("ggir-mg.csv");
        test::writeText(mgPath, mg);
        const std::string error = test::readError(mgPath);
        QVERIFY2(error.find("--units mg") != std::string::npos, error.c_str());
        ReadOptions inMg;
        inMg.units = Units::Milligravity;
        const test::Recording m = test::readAllSamples(mgPath, inMg);
        QCOMPARE(m.samples.size(), plain.samples.size());
        QVERIFY(worstDifference(m.samples.x, plain.samples.x) < 1e-6);
        QVERIFY(worstDifference(m.samples.z, plain.samples.z) < 1e-6);
        QCOMPARE(m.info.units, std::string("mg (converted to g) (as given)"));
    }

    // omconvert -csv-format:ag: an ActiLife-style header of its own ("GT3X+ omconvert
    // ActiLife v6.13.3 Firmware v3.0.0 date format dd/MM/yyyy at N Hz", a NEO1D serial),
    // the column names and x, y, z with 3 decimals. From a real .cwa.
    void omconvertsActilifeFormReadsAsItsCwa() {
        ACCELCAL_SHARED_FILE(source, "data/cwa/ax3_testfile.cwa");
        const test::Recording cwa = test::readAllSamples(source);
        const SampleChunk& c = cwa.samples;
        const double rate = std::round(cwa.info.nominalRateHz);
        const std::string start = formatIsoDateTime(c.timeS.front());  // yyyy-MM-dd hh:mm:ss
        char first[200];
        std::snprintf(first, sizeof first,
                      "------------ Data File Created By ActiGraph GT3X+ omconvert ActiLife "
                      "v6.13.3 Firmware v3.0.0 date format dd/MM/yyyy at %g Hz  Filter Normal "
                      "-----------",
                      rate);
        std::vector<std::string> lines = {first,
                                          "Serial Number: NEO1DXXXXXXXX",
                                          "Start Time " + start.substr(11, 8),
                                          "Start Date " + start.substr(8, 2) + "/" +
                                              start.substr(5, 2) + "/" + start.substr(0, 4),
                                          "Epoch Period (hh:mm:ss) 00:00:00",
                                          "Download Time " + start.substr(11, 8),
                                          "Download Date " + start.substr(8, 2) + "/" +
                                              start.substr(5, 2) + "/" + start.substr(0, 4),
                                          "Current Memory Address: 0",
                                          "Current Battery Voltage: 4.22     Mode = 12",
                                          std::string(50, '-'),
                                          "Accelerometer X,Accelerometer Y,Accelerometer Z"};
        for (std::size_t i = 0; i < c.size(); ++i) {
            char row[100];
            std::snprintf(row, sizeof row, "%.3f,%.3f,%.3f", c.x[i], c.y[i], c.z[i]);
            lines.push_back(row);
        }
        const std::string path = file("omconvert-ag.csv");
        test::writeText(path, joined(lines));
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(r.info.format, std::string("actilife-csv"));
        // Rows of exact zeros are ActiLife's fill and dropped; this recording has none.
        QCOMPARE(r.samples.size(), c.size());
        QVERIFY(worstDifference(r.samples.x, c.x) <= 5e-4 + 1e-7);
        QVERIFY(worstDifference(r.samples.z, c.z) <= 5e-4 + 1e-7);
        // No times in the file: the header's start and rate, to the second it gives.
        QVERIFY(std::fabs(r.samples.timeS.front() - c.timeS.front()) < 1);
        QCOMPARE(r.info.nominalRateHz, rate);
    }

    // cwa-convert -t:excel writes days since 1899-12-30, -t:matlab days since year 0: read
    // as seconds they would be a rate of millions of Hz. Refused, naming the exporter's
    // option that writes seconds.
    void serialDayTimesAreRefusedWithTheOptionThatWritesSeconds() {
        ACCELCAL_SHARED_FILE(source, "data/cwa/ax3_testfile.cwa");
        const test::Recording cwa = test::readAllSamples(source);
        for (const double originDays : {25569.0, 719529.0}) {
            std::string text;
            for (std::size_t i = 0; i < 2000; ++i) {
                char row[160];
                std::snprintf(row, sizeof row, "%0.12f,%f,%f,%f\n",
                              cwa.samples.timeS[i] / 86400 + originDays, cwa.samples.x[i],
                              cwa.samples.y[i], cwa.samples.z[i]);
                text += row;
            }
            const std::string path = file("excel-days.csv");
            test::writeText(path, text);
            const std::string error = test::readError(path);
            QVERIFY2(error.find("days") != std::string::npos &&
                         error.find("-t:timestamp") != std::string::npos,
                     error.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(ExporterCsvTest)
#include "test_exporter_csv.moc"
