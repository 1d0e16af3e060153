// SPDX-License-Identifier: GPL-3.0-or-later
// Exports and coefficient reuse: the corrected CSV follows the model exactly and keeps
// the input's time form; re-calibrating it gives identity; an interrupted export leaves
// nothing; GGIR's coefficient CSV round-trips and GGIR's own report is read; given
// coefficients are judged as documented.
#include <QProcess>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "accelcal/coefficient_files.h"
#include "accelcal/corrected_export.h"
#include "accelcal/error.h"
#include "accelcal/pipeline.h"
#include "accelcal/simulate.h"
#include "test_support.h"
#include "text/csv_fields.h"

using namespace accelcal;
using accelcal::test::readAllSamples;
using accelcal::test::writeText;

namespace {

SimulationOptions smallSimulation(double days = 0.5) {
    SimulationOptions o;
    o.days = days;
    o.rateHz = 10;
    o.seed = 42;
    return o;
}

Coefficients someCoefficients() {
    Coefficients c;
    c.offsetG = {0.011, -0.023, 0.0371};
    c.scale = {0.981, 1.0123, 1.0042};
    c.temperatureCoefficientGPerC = {0.0008, -0.0004, 0.0011};
    c.referenceTemperatureC = 27.5;
    return c;
}

// A small recording with or without temperature, exported with someCoefficients() twice:
// as CSV (what a binary form is compared with) and as `file`, whose name picks the form.
struct TwoExports {
    SimulationOptions simulation;
    Coefficients coefficients;
    CorrectedExport written;  // of `file`
};
TwoExports exportAsCsvAnd(bool temperature, const std::string& csv, const std::string& file) {
    TwoExports e{smallSimulation(0.02), someCoefficients(), {}};
    e.simulation.temperature = temperature;
    if (!temperature) e.coefficients.temperatureCoefficientGPerC = {0, 0, 0};
    {
        SimulatedRecording source(e.simulation);
        writeCorrected(source, e.coefficients, csv);
    }
    SimulatedRecording source(e.simulation);
    e.written = writeCorrected(source, e.coefficients, file);
    return e;
}

// The samples whose x, y, z as an export holds them (valueOf(i, g) fills g and returns
// the time it holds, or NaN when it holds none) are not Coefficients::apply's value as
// float32, or whose time differs: their count, with the samples counted.
std::pair<std::size_t, std::size_t> mismatchesWithApply(
    const TwoExports& e, const std::function<double(std::size_t, float (&)[3])>& valueOf) {
    SimulatedRecording again(e.simulation);
    SampleChunk chunk;
    std::size_t i = 0, mismatches = 0;
    while (again.read(chunk))
        for (std::size_t k = 0; k < chunk.size(); ++k, ++i) {
            float g[3];
            const double t = valueOf(i, g);
            const double tC = e.simulation.temperature ? chunk.temperatureC[k] : 0;
            const Coefficients& c = e.coefficients;
            mismatches += (!std::isnan(t) && t != chunk.timeS[k]) ||
                          g[0] != static_cast<float>(c.apply(0, chunk.x[k], tC)) ||
                          g[1] != static_cast<float>(c.apply(1, chunk.y[k], tC)) ||
                          g[2] != static_cast<float>(c.apply(2, chunk.z[k], tC));
        }
    return {mismatches, i};
}

// A CSV line as GGIR's reader, data.table::fread, splits it (its documented behaviour,
// data.table issue 4779, open): a field that starts with a quote runs to the quote
// before a separator or the line's end, doubled quotes in it kept as they are; a bare
// field runs to the next separator, quotes in it are text, spaces at its ends stripped.
std::vector<std::string> freadFields(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t i = 0;
    while (i <= line.size()) {
        std::string field;
        if (i < line.size() && line[i] == '"') {
            std::size_t end = i + 1;
            while (end < line.size() &&
                   !(line[end] == '"' && (end + 1 == line.size() || line[end + 1] == ',')))
                ++end;
            field = line.substr(i + 1, end - i - 1);
            i = end + 2;
        } else {
            const std::size_t end = std::min(line.find(',', i), line.size());
            field = line.substr(i, end - i);
            const auto first = field.find_first_not_of(' '), last = field.find_last_not_of(' ');
            field = first == std::string::npos ? "" : field.substr(first, last - first + 1);
            i = end + 1;
        }
        fields.push_back(field);
    }
    return fields;
}

std::vector<std::string> filesIn(const QString& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir.toStdString()))
        names.push_back(e.path().filename().string());
    return names;
}

}  // namespace

class ExportsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

private slots:
    void correctedValuesFollowTheModel() {
        const SimulationOptions o = smallSimulation();
        const Coefficients c = someCoefficients();
        SimulatedRecording source(o);
        const CorrectedExport e = writeCorrected(source, c, path("model.csv"));
        // The raw samples again, and the file read back by accelcal's own CSV reader.
        SimulatedRecording again(o);
        SampleChunk raw, chunk;
        while (again.read(chunk)) {
            raw.timeS.insert(raw.timeS.end(), chunk.timeS.begin(), chunk.timeS.end());
            raw.x.insert(raw.x.end(), chunk.x.begin(), chunk.x.end());
            raw.y.insert(raw.y.end(), chunk.y.begin(), chunk.y.end());
            raw.z.insert(raw.z.end(), chunk.z.begin(), chunk.z.end());
            raw.temperatureC.insert(raw.temperatureC.end(), chunk.temperatureC.begin(),
                                    chunk.temperatureC.end());
        }
        ReadOptions g;
        g.units = Units::G;
        const auto back = readAllSamples(e.path, g);
        QCOMPARE(e.samples, static_cast<std::uint64_t>(raw.size()));
        QCOMPARE(back.samples.size(), raw.size());
        QCOMPARE(back.info.valueDecimals, 5);
        double worstG = 0, worstTimeS = 0, worstTemperature = 0;
        const std::vector<float>* axes[3] = {&raw.x, &raw.y, &raw.z};
        const std::vector<float>* read[3] = {&back.samples.x, &back.samples.y, &back.samples.z};
        for (std::size_t i = 0; i < raw.size(); ++i) {
            for (int a = 0; a < 3; ++a) {
                const double expected = c.apply(a, (*axes[a])[i], raw.temperatureC[i]);
                worstG = std::max(worstG, std::fabs((*read[a])[i] - expected));
            }
            worstTimeS = std::max(worstTimeS, std::fabs(back.samples.timeS[i] - raw.timeS[i]));
            worstTemperature =
                std::max(worstTemperature,
                         std::fabs(double(back.samples.temperatureC[i]) - raw.temperatureC[i]));
        }
        qInfo(
            "%zu samples: worst |written - model| %.2g g, time %.2g s, temperature %.2g °C; %.1f "
            "MB of text",
            raw.size(), worstG, worstTimeS, worstTemperature, e.bytes / 1e6);
        QVERIFY(worstG <= 0.5e-5 + 1e-6);  // 5 decimals, float32 read back
        QVERIFY(worstTimeS < 1e-6);
        QVERIFY(worstTemperature <= 0.005 + 1e-4);
    }

    void recalibratingTheCorrectedRecordingGivesIdentity() {
        const SimulationOptions o = smallSimulation(2);
        SimulatedRecording source(o);
        const FileCalibration first = calibrateReader(source, {});
        QVERIFY(first.result.accepted);
        SimulatedRecording again(o);
        writeCorrected(again, first.result.applied(), path("corrected.csv"));
        const FileCalibration second = calibrateFile(path("corrected.csv"), {});
        const Coefficients& c = second.result.coefficients;
        double offsetMg = 0, scale = 0, slope = 0;
        for (int a = 0; a < 3; ++a) {
            offsetMg = std::max(offsetMg, std::fabs(c.offsetG[a]) * 1000);
            scale = std::max(scale, std::fabs(c.scale[a] - 1));
            slope = std::max(slope, std::fabs(c.temperatureCoefficientGPerC[a]));
        }
        qInfo(
            "first fit %.2f -> %.3f mg; re-fit of the corrected file: |offset| %.4f mg, |scale - "
            "1| %.2g, "
            "|slope| %.2g g/°C, error %.3f -> %.3f mg, %s",
            first.result.errorBeforeMg, first.result.errorAfterMg, offsetMg, scale, slope,
            second.result.errorBeforeMg, second.result.errorAfterMg,
            second.result.accepted ? "accepted" : "refused");
        QVERIFY(second.result.accepted);  // an already calibrated recording is not "refused"
        QVERIFY(second.result.errorBeforeMg < 2);
        QVERIFY(second.result.errorAfterMg < 2);
        QVERIFY(offsetMg < 0.05);
        QVERIFY(scale < 1e-4);
        QVERIFY(slope < 1e-5);
    }

    void timesKeepTheInputsForm_data() {
        QTest::addColumn<QString>("header");
        QTest::addColumn<QStringList>("times");
        QTest::newRow("iso with T and zone")
            << "time,x,y,z"
            << QStringList{"2024-03-01T10:00:00.000+01:00", "2024-03-01T10:00:00.040+01:00",
                           "2024-03-01T10:00:00.080+01:00"};
        QTest::newRow("iso utc") << "timestamp,x,y,z"
                                 << QStringList{"2024-03-01 10:00:59.96Z",
                                                "2024-03-01 10:00:59.98Z",
                                                "2024-03-01 10:01:00.00Z"};
        QTest::newRow("unix ms") << "time,x,y,z"
                                 << QStringList{"1709283600000", "1709283600040", "1709283600080"};
        QTest::newRow("unix s") << "time,x,y,z"
                                << QStringList{"1709283600.000", "1709283600.040",
                                               "1709283600.080"};
        QTest::newRow("elapsed") << "time,x,y,z" << QStringList{"0.00", "0.04", "0.08"};
    }

    void timesKeepTheInputsForm() {
        QFETCH(QString, header);
        QFETCH(QStringList, times);
        std::string text = header.toStdString() + "\n";
        for (const QString& t : times)
            text += t.toStdString() + ",0.0100,-0.0200,0.9900\n";
        const std::string in = path("times-in.csv"), out = path("times-out.csv");
        writeText(in, text);
        ReadOptions g;
        g.units = Units::G;
        auto reader = openRecording(in, g);
        writeCorrected(*reader, Coefficients{}, out);
        QFile f(QString::fromStdString(out));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).trimmed().split('\n');
        QCOMPARE(lines.size(), times.size() + 1);
        QCOMPARE(lines[0], QString("time,x,y,z"));
        for (int i = 0; i < times.size(); ++i) {
            QCOMPARE(lines[i + 1].section(',', 0, 0), times[i]);
            QCOMPARE(lines[i + 1].section(',', 1), QString("0.01000,-0.02000,0.99000"));
        }
    }

    // The gzip export is several members (4 MiB of text each, compressed on their own):
    // one gzip file for every reader, that decompresses to the plain export byte for byte.
    void aGzipExportOfSeveralMembersIsThePlainTextForEveryReader() {
        SimulationOptions o = smallSimulation(0.3);
        o.rateHz = 50;
        const std::string plain = path("members.csv"), gz = path("members.csv.gz");
        {
            SimulatedRecording source(o);
            writeCorrected(source, someCoefficients(), plain);
        }
        {
            SimulatedRecording source(o);
            writeCorrected(source, someCoefficients(), gz);
        }
        QFile f(QString::fromStdString(plain));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.size() > 3 * (4 << 20));
        auto output = [](const QString& program, const QStringList& arguments) {
            QProcess p;
            p.start(program, arguments);
            p.waitForFinished(60000);
            return p.exitCode() == 0 ? p.readAllStandardOutput() : QByteArray("failed");
        };
        const QString file = QString::fromStdString(gz);
        QVERIFY(output("gzip", {"-dc", file}) == text);
        QVERIFY(output("/usr/bin/python3",
                       {"-c",
                        "import gzip, sys; sys.stdout.buffer.write(gzip.open(sys.argv[1]).read())",
                        file}) == text);
        // zlib's gzread, as accelcal reads a .csv.gz.
        const test::Recording fromGz = test::readAllSamples(gz),
                              fromPlain = test::readAllSamples(plain);
        QCOMPARE(fromGz.samples.size(), fromPlain.samples.size());
        QVERIFY(fromGz.samples.x == fromPlain.samples.x &&
                fromGz.samples.timeS == fromPlain.samples.timeS);
        QCOMPARE(fromGz.info.notes, fromPlain.info.notes);  // not cut short
    }

    // The .npy export as numpy reads it: the dtype the header declares, every record in
    // place, the same samples as the CSV export of the same recording (to its decimals),
    // and x, y, z exactly the corrected value (Coefficients::apply) as float32.
    void aNpyExportIsWhatNumpyReadsAndWhatTheCsvSays() {
        for (const bool temperature : {true, false}) {
            const std::string csv = path("numpy.csv"), npy = path("numpy.npy");
            const TwoExports two = exportAsCsvAnd(temperature, csv, npy);
            const CorrectedExport& e = two.written;
            QCOMPARE(QFileInfo(QString::fromStdString(npy)).size(), qint64(e.bytes));

            QProcess python;
            python.start("/usr/bin/python3",
                         {"-c", R"(
import sys, numpy
a = numpy.load(sys.argv[1])
t = numpy.loadtxt(sys.argv[2], delimiter=',', skiprows=1, ndmin=2)
names = ','.join(a.dtype.names)
assert len(a) == len(t), (len(a), len(t))
worst = [float(numpy.max(numpy.abs(a[n].astype(float) - t[:, k])))
         for k, n in enumerate(a.dtype.names)]
print(names, len(a), a.dtype.itemsize, ' '.join('%.3g' % w for w in worst))
)",
                          QString::fromStdString(npy), QString::fromStdString(csv)});
            QVERIFY(python.waitForFinished(120000));
            const QString said = QString::fromUtf8(python.readAllStandardOutput()).trimmed();
            QVERIFY2(python.exitCode() == 0,
                     qPrintable(QString::fromUtf8(python.readAllStandardError())));
            qInfo("numpy read: %s", qPrintable(said));
            const QStringList words = said.split(' ');
            QCOMPARE(words[0], QString(temperature ? "time,x,y,z,temperature" : "time,x,y,z"));
            QCOMPARE(words[1].toULongLong(), e.samples);
            QCOMPARE(words[2].toInt(), temperature ? 24 : 20);
            QVERIFY(words[3].toDouble() < 0.006);  // the CSV's times have 2 decimals
            for (int k = 4; k < 7; ++k)            // the CSV's 5-7 decimals, float32
                QVERIFY2(words[k].toDouble() < 6e-6, qPrintable(said));
            if (temperature) QVERIFY(words[7].toDouble() < 0.006);

            // Our own bytes, record by record, against the library's one formula.
            QFile f(QString::fromStdString(npy));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            const std::size_t headerBytes = 10 + static_cast<unsigned char>(bytes[8]) +
                                            256u * static_cast<unsigned char>(bytes[9]);
            QCOMPARE(headerBytes % 64, std::size_t{0});
            const std::size_t record = temperature ? 24 : 20;
            QCOMPARE(std::size_t(bytes.size()), headerBytes + e.samples * record);
            const auto [mismatches, samples] =
                mismatchesWithApply(two, [&](std::size_t i, float(&g)[3]) {
                    const char* at = bytes.constData() + headerBytes + i * record;
                    double t;
                    std::memcpy(&t, at, 8);
                    std::memcpy(g, at + 8, 12);
                    return t;
                });
            QCOMPARE(samples, std::size_t(e.samples));
            QCOMPARE(mismatches, std::size_t{0});
        }
    }

    // The HDF5 export as h5py (Debian's, on its own libhdf5 binding) reads it: one dataset
    // per column with its units, every sample, the same values as the CSV export (to its
    // decimals) and x, y, z exactly the corrected value (Coefficients::apply) as float32.
    void anHdf5ExportIsWhatH5pyReadsAndWhatTheCsvSays() {
        for (const bool temperature : {true, false}) {
            const std::string csv = path("hdf5.csv"), h5 = path("hdf5.h5"), xyz = path("hdf5.xyz");
            const TwoExports two = exportAsCsvAnd(temperature, csv, h5);
            const CorrectedExport& e = two.written;
            QCOMPARE(QFileInfo(QString::fromStdString(h5)).size(), qint64(e.bytes));

            QProcess python;
            python.start("/usr/bin/python3",
                         {"-c", R"(
import sys, h5py, numpy
f = h5py.File(sys.argv[1], 'r')
t = numpy.loadtxt(sys.argv[2], delimiter=',', skiprows=1, ndmin=2)
names = [n for n in ('time', 'x', 'y', 'z', 'temperature') if n in f]
assert sorted(names) == sorted(f.keys()), list(f.keys())
assert all(len(f[n]) == len(t) for n in names), [len(f[n]) for n in names]
worst = [float(numpy.max(numpy.abs(f[n][:].astype(float) - t[:, k])))
         for k, n in enumerate(names)]
numpy.stack([f[n][:] for n in 'xyz'], axis=1).astype('<f4').tofile(sys.argv[3])
units = '|'.join(f[n].attrs['units'].decode() for n in names)
kinds = ','.join(f[n].dtype.str for n in names)
print(','.join(names), len(t), kinds, ' '.join('%.3g' % w for w in worst))
print(units)
print(f.attrs['software'].decode())
)",
                          QString::fromStdString(h5), QString::fromStdString(csv),
                          QString::fromStdString(xyz)});
            QVERIFY(python.waitForFinished(120000));
            const QStringList lines =
                QString::fromUtf8(python.readAllStandardOutput()).trimmed().split('\n');
            QVERIFY2(python.exitCode() == 0 && lines.size() == 3,
                     qPrintable(QString::fromUtf8(python.readAllStandardError())));
            qInfo("h5py read: %s", qPrintable(lines.join(" / ")));
            const QStringList words = lines[0].split(' ');
            QCOMPARE(words[0], QString(temperature ? "time,x,y,z,temperature" : "time,x,y,z"));
            QCOMPARE(words[1].toULongLong(), e.samples);
            QCOMPARE(words[2], QString(temperature ? "<f8,<f4,<f4,<f4,<f4" : "<f8,<f4,<f4,<f4"));
            QVERIFY(words[3].toDouble() < 0.006);  // the CSV's times have 2 decimals
            for (int k = 4; k < 7; ++k)            // the CSV's 5-7 decimals, float32
                QVERIFY2(words[k].toDouble() < 6e-6, qPrintable(lines[0]));
            if (temperature) QVERIFY(words[7].toDouble() < 0.006);
            QVERIFY2(lines[1].startsWith("s since 1970-01-01T00:00:00") &&
                         lines[1].endsWith(temperature ? "|g|g|g|degC" : "|g|g|g"),
                     qPrintable(lines[1]));
            QVERIFY(lines[2].startsWith("accelcal "));

            // What h5py read, value by value, against the library's one formula.
            QFile f(QString::fromStdString(xyz));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            QCOMPARE(std::size_t(bytes.size()), e.samples * 12);
            const auto [mismatches, samples] =
                mismatchesWithApply(two, [&](std::size_t i, float(&g)[3]) {
                    std::memcpy(g, bytes.constData() + i * 12, 12);
                    return std::nan("");  // the times were compared with the CSV's above
                });
            QCOMPARE(samples, std::size_t(e.samples));
            QCOMPARE(mismatches, std::size_t{0});
        }
    }

    void anInterruptedExportLeavesNothing() {
        const QString folder = dir_.filePath("interrupted");
        QDir().mkpath(folder);
        std::atomic<bool> cancel{false};
        Progress p;
        p.cancel = &cancel;
        int reports = 0;
        p.report = [&](double, std::string_view) {
            if (++reports == 3) cancel = true;  // a few chunks in
        };
        for (const char* name : {"/out.csv.gz", "/out.h5"}) {  // HDF5 writes its file itself
            SimulatedRecording source(smallSimulation(1));
            reports = 0;
            cancel = false;
            const std::string target = (folder + name).toStdString();
            QVERIFY_THROWS_EXCEPTION(Cancelled,
                                     writeCorrected(source, someCoefficients(), target, p));
            QVERIFY(filesIn(folder).empty());  // neither the file nor its partial temporary
        }
        // A reading error halfway: the same.
        std::string broken = "time,x,y,z\n";
        for (int i = 0; i < 200000; ++i)
            broken += std::to_string(i * 0.04) + ",0,0,1\n";
        writeText((folder + "/broken.csv").toStdString(), broken + "8000.00,zero,0,1\n");
        auto reader = openRecording((folder + "/broken.csv").toStdString());
        QVERIFY_THROWS_EXCEPTION(Error, writeCorrected(*reader, Coefficients{},
                                                       (folder + "/broken.out.csv").toStdString()));
        QCOMPARE(filesIn(folder), std::vector<std::string>{"broken.csv"});
        reader = openRecording((folder + "/broken.csv").toStdString());
        QVERIFY_THROWS_EXCEPTION(Error, writeCorrected(*reader, Coefficients{},
                                                       (folder + "/broken.out.h5").toStdString()));
        QCOMPARE(filesIn(folder), std::vector<std::string>{"broken.csv"});
    }

    void temperatureTermsNeedATemperature() {
        SimulationOptions o = smallSimulation(0.1);
        o.temperature = false;
        SimulatedRecording source(o);
        try {
            writeCorrected(source, someCoefficients(), path("no-temperature.csv"));
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("no temperature") != std::string::npos, e.what());
        }
        QVERIFY(!QFileInfo::exists(QString::fromStdString(path("no-temperature.csv"))));
    }

    void ggirCsvRoundTrips() {
        SimulatedRecording source(smallSimulation(2));
        const FileCalibration f = calibrateReader(source, {});
        QVERIFY(f.result.accepted);
        const CoefficientRecord written =
            recordOf(f.result, "day one.cwa", f.still.completeHours());
        writeText(path("ggir.csv"), ggirCsvHeader() +
                                        ggirCsvRow(recordOf(CalibrationResult{}, "other.bin", 3)) +
                                        ggirCsvRow(written));
        const CoefficientRecord back = readCoefficients(path("ggir.csv"), "day one.cwa");
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(back.coefficients.offsetG[a], written.coefficients.offsetG[a]);
            QCOMPARE(back.coefficients.scale[a], written.coefficients.scale[a]);
            QCOMPARE(back.coefficients.temperatureCoefficientGPerC[a],
                     written.coefficients.temperatureCoefficientGPerC[a]);
        }
        QCOMPARE(back.coefficients.referenceTemperatureC,
                 written.coefficients.referenceTemperatureC);
        QVERIFY(std::fabs(back.errorBeforeMg - written.errorBeforeMg) < 1e-9);
        QVERIFY(std::fabs(back.errorAfterMg - written.errorAfterMg) < 1e-9);
        QCOMPARE(back.stillWindows, written.stillWindows);
        QCOMPARE(back.consideredHours, written.consideredHours);
        QCOMPARE(back.qc, written.qc);
        QCOMPARE(back.recording, std::string("day one.cwa"));
        // Two rows and no name: which one is meant is unknown, and the error says so.
        try {
            readCoefficients(path("ggir.csv"), "third.gt3x");
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("third.gt3x") != std::string::npos, e.what());
        }
    }

    // GGIR's own rules (GGIR 3.3-7, g.part1's retrieval, g.getmeta's rescaling; PEERS.md),
    // evaluated as R evaluates them on what we write: a row is taken by its filename; the
    // data become (raw + offset) * scale, then, with a temperature column and a
    // meantempcal of length one (an NA has length one too), + (T - meantempcal) /
    // (1 / temperature.offset). Every row we write must give finite values equal to ours.
    void ggirAppliesEveryRowWeWriteAsWeMeanIt() {
        SimulatedRecording withT(smallSimulation(2));
        const FileCalibration fitted = calibrateReader(withT, {});
        QVERIFY(fitted.result.accepted && fitted.result.coefficients.usesTemperature());
        // A fit without temperature terms (--no-temperature, or a recording without a
        // temperature column): zero slopes and no reference temperature.
        CalibrationResult flat = fitted.result;
        flat.coefficients.temperatureCoefficientGPerC = {0, 0, 0};
        flat.coefficients.referenceTemperatureC = std::nan("");
        QVERIFY(!flat.applied().usesTemperature());
        CalibrationResult refused = fitted.result;
        refused.accepted = false;  // applies identity
        std::vector<CoefficientRecord> records = {
            recordOf(fitted.result, "with temperature.cwa", 24), recordOf(flat, "without.bin", 24),
            recordOf(refused, "refused \"quoted\" name.cwa", 24)};
        records[0].serial = "AX3-42";
        std::string csv = ggirCsvHeader();
        for (const CoefficientRecord& r : records)
            csv += ggirCsvRow(r);
        writeText(path("ggir-rules.csv"), csv);
        std::ifstream in(path("ggir-rules.csv"));
        std::string line;
        std::getline(in, line);
        const std::vector<std::string> header = splitCsvLine(line);
        auto column = [&](const std::string& name) {
            const auto it = std::find(header.begin(), header.end(), name);
            return it == header.end() ? -1 : static_cast<int>(it - header.begin());
        };
        QVERIFY(column("device.serial.number") >= 0);
        auto rNumber = [](const std::string& field) {
            return field == "NA" ? std::nan("") : std::stod(field);
        };
        for (const CoefficientRecord& r : records) {
            QVERIFY(std::getline(in, line));
            const std::vector<std::string> row = freadFields(line);
            QCOMPARE(row[static_cast<std::size_t>(column("filename"))],
                     r.recording);  // GGIR's exact match
            QCOMPARE(row[static_cast<std::size_t>(column("device.serial.number"))], r.serial);
            const char* axis[3] = {"x", "y", "z"};
            for (double temperatureC : {18.0, 31.5}) {
                for (const double raw : {-1.0, 0.2, 0.9}) {
                    for (int a = 0; a < 3; ++a) {
                        const auto get = [&](const std::string& name) {
                            return rNumber(row[static_cast<std::size_t>(column(name))]);
                        };
                        const double offset = get(std::string("offset.") + axis[a]);
                        const double scale = get(std::string("scale.") + axis[a]);
                        const double tOffset = get(std::string("temperature.offset.") + axis[a]);
                        const double meantempcal = get("meantempcal");
                        const double ggir =
                            (raw + offset) * scale + (temperatureC - meantempcal) / (1.0 / tOffset);
                        const double ours = r.coefficients.apply(a, raw, temperatureC);
                        QVERIFY2(std::isfinite(ggir),
                                 qPrintable(QString::fromStdString(r.recording)));
                        QVERIFY2(std::fabs(ggir - ours) < 1e-12,
                                 qPrintable(QString("%1 axis %2: GGIR %3, ours %4")
                                                .arg(QString::fromStdString(r.recording))
                                                .arg(a)
                                                .arg(ggir, 0, 'g', 15)
                                                .arg(ours, 0, 'g', 15)));
                    }
                }
            }
        }
        // And read back by us, the rows mean the same.
        for (const CoefficientRecord& r : records) {
            const CoefficientRecord back = readCoefficients(path("ggir-rules.csv"), r.recording);
            for (int a = 0; a < 3; ++a)
                QVERIFY(std::fabs(back.coefficients.apply(a, 0.5, 25) -
                                  r.coefficients.apply(a, 0.5, 25)) < 1e-12);
            QCOMPARE(back.serial, r.serial);
        }
    }

    // Every name we give a row is read back by fread as the name itself; the names GGIR
    // cannot match are known, and the study table leaves them out with a warning.
    void ggirReadsEveryNameWeGiveARow() {
        for (const std::string name : {"plain.cwa", "with, comma.bin", "a \"quoted\" name.cwa",
                                       " spaced .csv", "it's.bin", "semi;colon.cwa"}) {
            QVERIFY2(ggirUnmatchableName(name).empty(), name.c_str());
            const std::string row = ggirCsvRow(recordOf(CalibrationResult{}, name, 1));
            QCOMPARE(freadFields(row.substr(0, row.size() - 1)).front(), name);
            QCOMPARE(splitCsvLine(row.substr(0, row.size() - 1)).front(), name);  // and by us
        }
        for (const std::string name :
             {"meta_P01.cwa", "P01meta_.cwa", "\"start.cwa", "x\",y.cwa", "end\" ", "a\"\nb"})
            QVERIFY2(!ggirUnmatchableName(name).empty(), name.c_str());
    }

    // GGIR's sep_reports = ";" and dec_reports = "," write the report so; fread reads it.
    void readsSemicolonReportsWithDecimalCommas() {
        writeText(path("report-semicolon.csv"),
                  "\"filename\";\"scale.x\";\"scale.y\";\"scale.z\";\"offset.x\";\"offset.y\";"
                  "\"offset.z\";"
                  "\"temperature.offset.x\";\"temperature.offset.y\";\"temperature.offset.z\";"
                  "\"meantempcal\";"
                  "\"cal.error.start\";\"cal.error.end\";\"QCmessage\"\n"
                  "\"wrist.bin\";1,01204;0,99123;0,98765;0,01234;-0,02345;0,00345;0,000123;-0,"
                  "00045;0,00067;"
                  "24,5;0,02123;0,00234;\"recalibration done, no problems detected\"\n");
        const CoefficientRecord r = readCoefficients(path("report-semicolon.csv"), "wrist.bin");
        QCOMPARE(r.coefficients.scale[0], 1.01204);
        QCOMPARE(r.coefficients.offsetG[1], -0.02345);
        QCOMPARE(r.coefficients.temperatureCoefficientGPerC[2], 0.00067);
        QCOMPARE(r.coefficients.referenceTemperatureC, 24.5);
        QVERIFY(std::fabs(r.errorAfterMg - 2.34) < 1e-9);
        QCOMPARE(r.qc, std::string("recalibration done, no problems detected"));
        QVERIFY(r.notes.empty());
    }

    void readsGgirsOwnQualityReport() {
        // The layout of GGIR's QC/data_quality_report.csv: more columns than backup.cal.coef
        // needs, mean.temp for the reference temperature, NA for a file that failed.
        writeText(
            path("data_quality_report.csv"),
            "\"filename\",\"file.corrupt\",\"file.too.short\",\"use.temperature\",\"scale.x\","
            "\"scale.y\","
            "\"scale.z\",\"offset.x\",\"offset.y\",\"offset.z\",\"temperature.offset.x\","
            "\"temperature.offset.y\","
            "\"temperature.offset.z\",\"cal.error.start\",\"cal.error.end\",\"n.10sec.windows\","
            "\"n.hours.considered\",\"QCmessage\",\"mean.temp\",\"device.serial.number\"\n"
            "\"broken.bin\",TRUE,FALSE,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,\"\",NA,\"\"\n"
            "\"wrist.bin\",FALSE,FALSE,TRUE,1.01204,0.99123,0.98765,0.01234,-0.02345,0.00345,0."
            "000123,-0.00045,"
            "0.00067,0.02123,0.00234,1234,168,\"recalibration done, no problems "
            "detected\",23.456,\"012345\"\n");
        const CoefficientRecord r = readCoefficients(path("data_quality_report.csv"), "wrist.bin");
        QCOMPARE(r.coefficients.scale[0], 1.01204);
        QCOMPARE(r.coefficients.offsetG[1], -0.02345);
        // mean.temp is the whole recording's mean temperature, not the fit's reference:
        // GGIR applies no temperature term from this file, and neither do we.
        QVERIFY(!r.coefficients.usesTemperature());
        for (int a = 0; a < 3; ++a)
            QCOMPARE(r.coefficients.temperatureCoefficientGPerC[a], 0.0);
        QVERIFY(hasFinding(r.notes, finding::kTemperatureTermsDropped));
        QVERIFY(std::fabs(r.errorAfterMg - 2.34) < 1e-9);
        QCOMPARE(r.stillWindows, std::size_t(1234));
        QCOMPARE(r.serial, std::string("012345"));
        QCOMPARE(r.qc, std::string("recalibration done, no problems detected"));
        try {
            readCoefficients(path("data_quality_report.csv"), "broken.bin");
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("not a number") != std::string::npos, e.what());
        }
    }

    void givenCoefficientsAreJudged() {
        const SimulationOptions o = smallSimulation(2);
        SimulatedRecording source(o);
        const FileCalibration f = calibrateReader(source, {});
        const StillPoints points = gatherStillPoints(f.features, f.still);
        const CalibrationOptions options;
        // The simulation's truth helps: applied, error down.
        const CalibrationResult good =
            evaluateGivenCoefficients(points, {o.truth, "truth.json", 1.0}, true, options);
        QVERIFY(good.accepted);
        QVERIFY(good.errorAfterMg < 1);
        QCOMPARE(good.coefficientsFrom, std::string("truth.json"));
        QVERIFY(good.briefReport().find("applied") != std::string::npos);
        // Coefficients of another device that make it worse: not applied.
        Coefficients wrong = o.truth;
        wrong.offsetG = {-0.05, 0.06, -0.04};
        const CalibrationResult bad =
            evaluateGivenCoefficients(points, {wrong, "other.json", 1.0}, true, options);
        QVERIFY(!bad.accepted);
        QCOMPARE(bad.findings.front().code, std::string(finding::kGivenRefused));
        QVERIFY(hasFinding(bad.findings, finding::kGivenWorse));
        QVERIFY(bad.applied().isIdentity());
        // No still windows to judge them on (a short lab recording): applied, and said so.
        const CalibrationResult blind =
            evaluateGivenCoefficients(StillPoints{}, {o.truth, "truth.json", 1.0}, true, options);
        QVERIFY(blind.accepted);
        QVERIFY(hasFinding(blind.findings, finding::kGivenUnchecked));
        // A recording without temperature: the terms are dropped, and said so.
        const CalibrationResult flat =
            evaluateGivenCoefficients(StillPoints{}, {o.truth, "truth.json", 1.0}, false, options);
        QVERIFY(flat.accepted && !flat.coefficients.usesTemperature());
        QVERIFY(hasFinding(flat.findings, finding::kTemperatureTermsDropped));
        // Implausible ones never apply.
        Coefficients implausible = o.truth;
        implausible.scale[1] = 0.5;
        QVERIFY(
            !evaluateGivenCoefficients(points, {implausible, "x", 1.0}, true, options).accepted);
        // Their own uncertainty decides too: above the limit, not applied; not known
        // (GGIR's CSV), applied with a warning.
        const CalibrationResult uncertain =
            evaluateGivenCoefficients(points, {o.truth, "loose.json", 9.0}, true, options);
        QVERIFY(!uncertain.accepted);
        QVERIFY(hasFinding(uncertain.findings, finding::kUncertaintyTooHigh));
        const CalibrationResult unknown =
            evaluateGivenCoefficients(points, {o.truth, "ggir.csv", std::nan("")}, true, options);
        QVERIFY(unknown.accepted);
        QVERIFY(hasFinding(unknown.findings, finding::kUncertaintyUnknown));
    }
};

QTEST_GUILESS_MAIN(ExportsTest)
#include "test_exports.moc"
