// SPDX-License-Identifier: GPL-3.0-or-later
// Device readers that trust timestamps, not headers. Each case is a file written by the
// format's own writer (tests/support/device_writers.h) with one thing wrong, as real
// devices and damaged files have it: a clock a few % off, a header rate 10x off, one
// glitched block 20 years ahead, time going back, a 60-day gap, an info.txt bomb,
// Latin-1 and CP1252 text, sentinel temperatures. Each reads right and calibrates as its
// CSV twin (the same samples written as CSV) does, or is refused with its own reason.
#include <QtTest>

#include <sys/resource.h>

#include <cmath>
#include <fstream>

#include "accelcal/corrected_export.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

using namespace accelcal;
using test::DeviceFileFaults;

namespace {

bool hasNote(const FileCalibration& f, const std::string& text) {
    for (const std::string& n : recordingNotes(f.info, f.features.timeline))
        if (n.find(text) != std::string::npos) return true;
    return false;
}

QString notesOf(const FileCalibration& f) {
    QString s;
    for (const std::string& n : recordingNotes(f.info, f.features.timeline))
        s += QString::fromStdString(n) + " | ";
    return s;
}

SimulationOptions simulation(double days, double rateHz, std::uint64_t seed = 31) {
    SimulationOptions o;
    o.days = days;
    o.rateHz = rateHz;
    o.seed = seed;
    return o;
}

// A source whose temperatures are -999 (a sentinel) for every 33rd sample.
class SentinelTemperatures : public SampleReader {
public:
    explicit SentinelTemperatures(SampleReader& inner) : inner_(inner) {}
    const RecordingInfo& info() const override { return inner_.info(); }
    double fractionRead() const override { return inner_.fractionRead(); }
    bool read(SampleChunk& chunk) override {
        if (!inner_.read(chunk)) return false;
        for (float& t : chunk.temperatureC)
            if (++count_ % 33 == 0) t = -999;
        return true;
    }

private:
    SampleReader& inner_;
    std::uint64_t count_ = 0;
};

// Peak resident memory of this process so far, in MB.
double peakMb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024;
}

}  // namespace

class TimestampsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    std::string file(const char* name) { return dir_.filePath(name).toStdString(); }

    // The CSV twin: the same simulated samples, as CSV.
    FileCalibration csvTwin(const SimulationOptions& o, const char* name) {
        writeSimulatedCsv(o, file(name));
        return calibrateFile(file(name), PipelineOptions{});
    }

    // Calibrated alike: both accepted or both not, the same still windows within 2 %,
    // coefficients within 0.5 mg / 5e-4.
    void sameCalibration(const FileCalibration& a, const FileCalibration& b) {
        QCOMPARE(a.result.accepted, b.result.accepted);
        const double still = static_cast<double>(b.still.windows.size());
        QVERIFY2(std::fabs(static_cast<double>(a.still.windows.size()) - still) <= 0.02 * still + 2,
                 qPrintable(QString("%1 vs %2 still windows")
                                .arg(a.still.windows.size())
                                .arg(b.still.windows.size())));
        for (int k = 0; k < 3; ++k) {
            QVERIFY(std::fabs(a.result.coefficients.offsetG[k] - b.result.coefficients.offsetG[k]) <
                    5e-4);
            QVERIFY(std::fabs(a.result.coefficients.scale[k] - b.result.coefficients.scale[k]) <
                    5e-4);
        }
    }

private slots:
    // Any AX3 or AX6 running more than 2 % slow got no complete window: judged against
    // the nominal rate, 976 samples in 10 s fell short of 98 % of 1,000.
    void cwaClocksFrom94To106HzCalibrateAsTheirCsvTwins_data() {
        QTest::addColumn<double>("trueRateHz");
        for (double r : {94.0, 97.6, 100.0, 103.0, 106.0})
            QTest::newRow(qPrintable(QString::number(r))) << r;
    }
    void cwaClocksFrom94To106HzCalibrateAsTheirCsvTwins() {
        QFETCH(double, trueRateHz);
        const SimulationOptions o = simulation(0.5, trueRateHz);
        {
            SimulatedRecording source(o);
            test::writeCwa(source, file("clock.cwa"), true, {.headerRateHz = 100});
        }
        const FileCalibration cwa = calibrateFile(file("clock.cwa"), PipelineOptions{});
        const FileCalibration csv = csvTwin(o, "clock.csv");
        qInfo("%.1f Hz (header 100 Hz): %zu of %zu windows complete (CSV %zu), %zu still, %s",
              trueRateHz, cwa.still.completeWindows, cwa.features.windows.size(),
              csv.still.completeWindows, cwa.still.windows.size(),
              cwa.result.briefReport().c_str());
        QVERIFY(std::fabs(cwa.features.timeline.measuredRateHz - trueRateHz) < 0.01 * trueRateHz);
        QVERIFY(cwa.still.completeWindows > 0.95 * static_cast<double>(csv.still.completeWindows));
        QVERIFY(cwa.result.accepted);
        sameCalibration(cwa, csv);
        if (std::fabs(trueRateHz - 100) > 1)
            QVERIFY2(hasNote(cwa, "windows were judged against the measured rate"),
                     qPrintable(notesOf(cwa)));
    }

    // A GENEActiv header rate 10x too low stretched the times tenfold: an 8.8-minute
    // recording passed the 25-minute gate.
    void geneactivHeaderRateTenTimesOffLosesToThePageTimes() {
        SimulationOptions o = simulation(8.8 / 1440, 85.7);
        {
            SimulatedRecording source(o);
            test::writeGeneactivBin(source, file("slow-header.bin"), {.headerRateHz = 8.57});
        }
        const FileCalibration f = calibrateFile(file("slow-header.bin"), PipelineOptions{});
        QVERIFY(std::fabs(f.info.nominalRateHz - 85.7) < 2);
        QCOMPARE(f.info.headerRateHz, 8.57);
        QVERIFY(f.info.rateSource.find("page times") != std::string::npos);
        QVERIFY(hasNote(f, "the page times were used"));
        QVERIFY(std::fabs(f.features.timeline.durationS() / 60 - 8.8) < 0.2);
        QVERIFY(!f.result.accepted);
        QVERIFY(hasFinding(f.result.findings, finding::kTooShort));
        // A day with the same header fault calibrates as its CSV twin does.
        o = simulation(0.5, 50);
        {
            SimulatedRecording source(o);
            test::writeGeneactivBin(source, file("day-wrong-header.bin"), {.headerRateHz = 5});
        }
        sameCalibration(calibrateFile(file("day-wrong-header.bin"), PipelineOptions{}),
                        csvTwin(o, "day-50.csv"));
    }

    // info.txt's rate below the records' dropped two thirds of the samples silently. (The
    // twin is the same .gt3x with a right info.txt: ActiLife's 3-decimal values differ
    // from a CSV's 5 by more than the comparison allows.)
    void gt3xRecordsOutvoteInfoTxt_data() {
        QTest::addColumn<double>("recordsHz");
        QTest::addColumn<double>("infoHz");
        QTest::newRow("info below the records") << 90.0 << 30.0;
        QTest::newRow("info above the records") << 30.0 << 100.0;
    }
    void gt3xRecordsOutvoteInfoTxt() {
        QFETCH(double, recordsHz);
        QFETCH(double, infoHz);
        const SimulationOptions o = simulation(0.5, recordsHz);
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("rate.gt3x"), {.headerRateHz = infoHz});
        }
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("rate-right.gt3x"));
        }
        const FileCalibration f = calibrateFile(file("rate.gt3x"), PipelineOptions{});
        const FileCalibration twin = calibrateFile(file("rate-right.gt3x"), PipelineOptions{});
        QCOMPARE(f.info.nominalRateHz, recordsHz);
        QCOMPARE(f.info.headerRateHz, infoHz);
        QCOMPARE(f.features.timeline.samples,
                 static_cast<std::uint64_t>(o.days * 86400 * recordsHz));
        QVERIFY2(hasNote(f, "the records hold"), qPrintable(notesOf(f)));
        QVERIFY(f.result.accepted);
        sameCalibration(f, twin);
    }

    // One .cwa block with a valid checksum and a time 20 years ahead discarded 91 % of
    // the recording; a block an hour back did too.
    void aGlitchedCwaBlockIsDroppedNotTheRecording_data() {
        QTest::addColumn<double>("glitchS");
        QTest::newRow("20 years ahead") << 20 * 365.25 * 86400;
        QTest::newRow("an hour back") << -3600.0;
    }
    void aGlitchedCwaBlockIsDroppedNotTheRecording() {
        QFETCH(double, glitchS);
        const SimulationOptions o = simulation(0.5, 100);
        {
            SimulatedRecording source(o);
            test::writeCwa(source, file("glitch.cwa"), true,
                           {.glitchBlock = 1500, .glitchS = glitchS});
        }
        const FileCalibration f = calibrateFile(file("glitch.cwa"), PipelineOptions{});
        const FileCalibration csv = csvTwin(o, "glitch.csv");
        QVERIFY2(hasNote(f, "1 blocks whose time was out of line"), qPrintable(notesOf(f)));
        QVERIFY(std::fabs(f.features.timeline.durationS() - csv.features.timeline.durationS()) < 2);
        QCOMPARE(f.features.timeline.samples,
                 csv.features.timeline.samples - 120);  // one block of 120
        sameCalibration(f, csv);
    }

    // A .gt3x whose time went backwards failed whole.
    void gt3xRecordsGoingBackAreDroppedNotTheFile() {
        const SimulationOptions o = simulation(0.5, 30);
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("back.gt3x"), {.glitchBlock = 5000, .glitchS = -7200});
        }
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("back-twin.gt3x"));
        }
        const FileCalibration f = calibrateFile(file("back.gt3x"), PipelineOptions{});
        QVERIFY2(hasNote(f, "records whose time went back"), qPrintable(notesOf(f)));
        // The dropped record's second is filled with the last sample, as any missing one.
        QCOMPARE(f.features.timeline.samples, static_cast<std::uint64_t>(o.days * 86400 * 30));
        const FileCalibration twin = calibrateFile(file("back-twin.gt3x"), PipelineOptions{});
        sameCalibration(f, twin);
        // And one 40 days ahead: dropped too (back in line with the records after it).
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("ahead.gt3x"),
                            {.glitchBlock = 5000, .glitchS = 40 * 86400.0});
        }
        const FileCalibration g = calibrateFile(file("ahead.gt3x"), PipelineOptions{});
        QVERIFY2(hasNote(g, "records whose time jumped more than a day ahead"),
                 qPrintable(notesOf(g)));
        QVERIFY(std::fabs(g.features.timeline.durationS() - o.days * 86400) < 2);
    }

    // A gap between records grew memory with its length (255 MB for a day, bad_alloc
    // for 60 days): the idle-sleep fill was allocated whole.
    void gt3xGapsAreFilledInChunksAndLongOnesLeftAsGaps() {
        const SimulationOptions o = simulation(0.25, 30);
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("gap60.gt3x"),
                            {.gapFromBlock = 3600, .gapS = 60 * 86400.0});
        }
        const double before = peakMb();
        const FileCalibration f = calibrateFile(file("gap60.gt3x"), PipelineOptions{});
        qInfo("60-day gap: %.1f h, %llu samples; peak memory %.0f MB before, %.0f MB after",
              f.features.timeline.durationS() / 3600,
              static_cast<unsigned long long>(f.features.timeline.samples), before, peakMb());
        QVERIFY2(hasNote(f, "left as gaps, not filled"), qPrintable(notesOf(f)));
        QCOMPARE(f.features.timeline.samples,
                 static_cast<std::uint64_t>(o.days * 86400 * 30));  // no fill
        QVERIFY(peakMb() < before + 200);
        // A gap of 20 h is filled as ActiLife fills idle sleep, but chunk by chunk.
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("gap20h.gt3x"),
                            {.gapFromBlock = 3600, .gapS = 20 * 3600.0});
        }
        std::unique_ptr<SampleReader> reader = openRecording(file("gap20h.gt3x"), {});
        SampleChunk chunk;
        std::size_t largest = 0;
        std::uint64_t samples = 0;
        while (reader->read(chunk)) {
            largest = std::max(largest, chunk.size());
            samples += chunk.size();
        }
        QCOMPARE(samples, static_cast<std::uint64_t>((o.days * 86400 + 20 * 3600) * 30));
        QVERIFY2(largest < 70000, qPrintable(QString::number(largest)));
    }

    // An info.txt that inflates to hundreds of MB took 3.1 GB.
    void aGt3xInfoTxtBombIsReadOnlyAsFarAsMetadataGoes() {
        const SimulationOptions o = simulation(0.1, 30);
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, file("bomb.gt3x"),
                            {.infoPaddingBytes = std::size_t(512) << 20});
        }
        const double before = peakMb();
        const FileCalibration f = calibrateFile(file("bomb.gt3x"), PipelineOptions{});
        qInfo(
            "info.txt of 512 MB inflated, %lld bytes on disk: peak memory %.0f MB before, %.0f MB "
            "after",
            static_cast<long long>(QFileInfo(QString::fromStdString(file("bomb.gt3x"))).size()),
            before, peakMb());
        QVERIFY2(hasNote(f, "info.txt holds more than 1 MiB"), qPrintable(notesOf(f)));
        QCOMPARE(f.info.nominalRateHz, 30.0);
        QVERIFY(peakMb() < before + 100);
    }

    // Any non-UTF-8 byte in metadata failed the file (json type_error.316).
    void textInAnyEncodingGivesAValidResult() {
        const SimulationOptions o = simulation(0.05, 25);
        SimulatedRecording a(o), b(o), c(o);
        test::writeCwa(a, file("latin1.cwa"), true, {.headerText = "_sn=Jos%E9&_p=left+wrist"});
        test::writeGeneactivBin(b, file("latin1.bin"), {.headerText = "M\xfcller"});
        test::writeGt3x(c, file("cp1252.gt3x"), {.headerText = "Zo\xeb \x96 test"});
        writeSimulatedCsv(o, file("cp1252.csv"));
        {
            // A CSV whose header names a column in CP1252 (an en dash, a degree sign).
            std::ifstream in(file("cp1252.csv"));
            std::string header, rest((std::istreambuf_iterator<char>(in.ignore(1 << 20, '\n'))),
                                     std::istreambuf_iterator<char>());
            std::ofstream out(file("cp1252-header.csv"), std::ios::binary);
            out << "time,x,y,z,temperature \xb0"
                   "C \x96 skin\n"
                << rest;
        }
        const std::pair<const char*, const char*> cases[] = {
            {"latin1.cwa", "Jos\xc3\xa9"},
            {"latin1.bin", "M\xc3\xbcller"},
            {"cp1252.gt3x", "Zo\xc3\xab \xe2\x80\x93 test"},
            {"cp1252-header.csv", ""}};
        for (const auto& [name, decoded] : cases) {
            const FileCalibration f = calibrateFile(file(name), PipelineOptions{});
            std::string json;
            try {
                // Kept: the names in these headers are subject fields (personal_metadata.h).
                json = resultToJson(f, {.keepPersonalMetadata = true});
            } catch (const std::exception& e) {
                QFAIL(qPrintable(QString("%1: %2").arg(name, e.what())));
            }
            QVERIFY(nlohmann::json::accept(json));
            if (*decoded) QVERIFY2(json.find(decoded) != std::string::npos, name);
        }
    }

    // A -999 °C sentinel in 3 % of the samples gave a reference temperature of -90 °C
    // and an accepted fit.
    void sentinelTemperaturesAreLeftOut() {
        const SimulationOptions o = simulation(1, 25);
        {
            SimulatedRecording inner(o);
            SentinelTemperatures source(inner);
            writeCorrected(source, Coefficients{}, file("sentinel.csv"));
        }
        const FileCalibration f = calibrateFile(file("sentinel.csv"), PipelineOptions{});
        const FileCalibration clean = csvTwin(o, "clean.csv");
        qInfo("sentinels: reference %.2f °C (clean %.2f °C), %s",
              f.result.coefficients.referenceTemperatureC,
              clean.result.coefficients.referenceTemperatureC, f.result.briefReport().c_str());
        QVERIFY2(hasNote(f, "temperature readings"), qPrintable(notesOf(f)));
        QVERIFY(std::fabs(f.result.coefficients.referenceTemperatureC -
                          clean.result.coefficients.referenceTemperatureC) < 0.05);
        QVERIFY(f.result.temperatureUsed);
        sameCalibration(f, clean);
    }
};

QTEST_GUILESS_MAIN(TimestampsTest)
#include "test_timestamps.moc"
