// SPDX-License-Identifier: GPL-3.0-or-later
// CSV times across a clock change, as exporters write them: ISO times with their UTC
// offset (which changes at the change), biobank's "+0100 [Europe/London]" form, and
// local times without a zone whose clock goes back an hour in autumn. Each is read on
// one clock that never goes back, and the corrected export writes every time as the
// input did, through the command line's path (a second read) and the desktop's (the
// samples held in memory). The truth: the instants the test wrote the file from.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "accelcal/corrected_export.h"
#include "accelcal/datetime.h"
#include "accelcal/loaded_recording.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

using namespace accelcal;

namespace {

constexpr double kRateHz = 10;
// Europe/London, 2014: BST (+01:00) until 2014-10-26 01:00:00 UTC, then GMT.
const double kChangeUtcS = static_cast<double>(daysFromCivil(2014, 10, 26)) * 86400 + 3600;
const double kStartUtcS = kChangeUtcS - 2 * 3600;
constexpr int kSamples = static_cast<int>(4 * 3600 * kRateHz);  // two hours either side

enum class Form { Zoned, Biobank, Local };

double utcOf(int i) {
    return kStartUtcS + i / kRateHz;
}
int offsetOf(int i) {
    return utcOf(i) < kChangeUtcS ? 3600 : 0;
}

std::string timeText(int i, Form form) {
    const int offset = offsetOf(i);
    const std::string local = formatIsoDateTime(utcOf(i) + offset, 1);
    if (form == Form::Local) return local;
    if (form == Form::Zoned) return local + formatUtcOffset(offset);
    return local + (offset ? "+0100" : "+0000") + " [Europe/London]";
}

std::string writeFile(const std::string& path, Form form) {
    std::ofstream out(path);
    out << "time,x,y,z\n";
    for (int i = 0; i < kSamples; ++i) {
        // Still in a few postures: values only so the file reads as a recording.
        const int posture = (i / 6000) % 3;
        out << timeText(i, form) << ',' << (posture == 0 ? 1 : 0) << ",0,"
            << (posture == 1   ? 1
                : posture == 2 ? -1
                               : 0)
            << '\n';
    }
    return path;
}

std::vector<std::string> timeColumn(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> times;
    while (std::getline(in, line))
        times.push_back(line.substr(0, line.find(',')));
    return times;
}

}  // namespace

class ClockChangesTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) { return dir_.filePath(name).toStdString(); }

    // Read on one clock: increasing, every sample at its instant (UTC for zoned text;
    // for local text, the local time before the change carried on).
    void expectOneClock(const std::string& path, Form form) {
        const test::Recording r = test::readAllSamples(path);
        QCOMPARE(static_cast<int>(r.samples.size()), kSamples);
        for (int i = 0; i < kSamples; ++i) {
            const double expected = form == Form::Local ? utcOf(i) + 3600 : utcOf(i);
            if (std::fabs(r.samples.timeS[static_cast<std::size_t>(i)] - expected) > 1e-6)
                QFAIL(qPrintable(QString("sample %1 (%2): %3, not %4")
                                     .arg(i)
                                     .arg(QString::fromStdString(timeText(i, form)))
                                     .arg(r.samples.timeS[static_cast<std::size_t>(i)], 0, 'f', 3)
                                     .arg(expected, 0, 'f', 3)));
        }
    }

    // The corrected file's times are the input's, text for text, by both export paths.
    void expectTimesWrittenBack(const std::string& path) {
        const std::vector<std::string> input = timeColumn(path);
        const std::string streamed = path + ".streamed.csv", held = path + ".held.csv";
        {
            const auto reader = openRecording(path);
            writeCorrected(*reader, Coefficients{}, streamed);
        }
        {
            const auto loaded = loadRecording(path, {}, {}, {}, 0);
            const auto reader = loaded->store.reader(loaded->info);
            writeCorrected(*reader, Coefficients{}, held);
        }
        for (const std::string& out : {streamed, held}) {
            const std::vector<std::string> written = timeColumn(out);
            QCOMPARE(written.size(), input.size());
            for (std::size_t i = 0; i < input.size(); ++i)
                if (written[i] != input[i])
                    QFAIL(qPrintable(
                        QString::fromStdString(out + ": line " + std::to_string(i + 2) + " says " +
                                               written[i] + ", the input " + input[i])));
        }
    }

private slots:
    void zonedTimesAcrossTheChange() {
        const std::string path = writeFile(file("zoned.csv"), Form::Zoned);
        expectOneClock(path, Form::Zoned);
        expectTimesWrittenBack(path);
        const FileCalibration f = calibrateFile(path, {});
        QCOMPARE(f.info.timeZone, std::string("+01:00 to +00:00"));
        const auto j = nlohmann::json::parse(resultToJson(f));
        // Each end with its own offset: the same instants as the file's first and last lines.
        QCOMPARE(j["start_time"].get<std::string>(),
                 formatIsoDateTime(utcOf(0) + 3600, 3) + "+01:00");
        QCOMPARE(j["end_time"].get<std::string>(),
                 formatIsoDateTime(utcOf(kSamples - 1), 3) + "+00:00");
        QCOMPARE(j["gaps"]["count"].get<int>(), 0);
    }

    void biobanksZoneNameForm() {
        const std::string path = writeFile(file("biobank.csv"), Form::Biobank);
        expectOneClock(path, Form::Biobank);
        const FileCalibration f = calibrateFile(path, {});
        QCOMPARE(f.info.timeZone, std::string("+01:00 to +00:00 (Europe/London)"));
        const auto t = parseIsoDateTime("2014-05-07T13:29:50.439+01:00[Europe/London]");
        QVERIFY(t && t->zoneOffsetS == 3600 && t->zoneName == "Europe/London");
        QVERIFY(!parseIsoDateTime(
            "2014-05-07 13:29:50 [Europe/London]"));  // a name alone gives no offset
        QVERIFY(!parseIsoDateTime("2014-05-07 13:29:50+01:00 [Europe/London"));
    }

    void localTimesWhoseClockGoesBack() {
        const std::string path = writeFile(file("local.csv"), Form::Local);
        expectOneClock(path, Form::Local);
        expectTimesWrittenBack(path);
        const FileCalibration f = calibrateFile(path, {});
        QCOMPARE(f.features.timeline.gaps.size(), std::size_t(0));
        QVERIFY(std::any_of(f.info.notes.begin(), f.info.notes.end(), [](const std::string& n) {
            return n.find("went back an hour 1 time") != std::string::npos;
        }));
        const auto j = nlohmann::json::parse(resultToJson(f));
        QCOMPARE(j["end_time"].get<std::string>(),
                 formatIsoDateTime(utcOf(kSamples - 1), 3));  // the last line's local time
    }

    // Not a clock change: two hours back is data out of order, and still refused.
    void otherStepsBackAreStillRefused() {
        const std::string path = file("back.csv");
        test::writeText(path,
                        "time,x,y,z\n2014-10-26 03:00:00.0,0,0,1\n2014-10-26 03:00:00.1,0,0,1\n"
                        "2014-10-26 01:00:00.0,0,0,1\n2014-10-26 01:00:00.1,0,0,1\n");
        QVERIFY2(test::readError(path).find("time goes backwards") != std::string::npos,
                 test::readError(path).c_str());
        const std::string mixed = file("mixed.csv");
        test::writeText(
            mixed, "time,x,y,z\n2014-10-26 03:00:00.0+01:00,0,0,1\n2014-10-26 03:00:00.1,0,0,1\n");
        QVERIFY2(test::readError(mixed).find("line 3") != std::string::npos &&
                     test::readError(mixed).find("has no UTC offset") != std::string::npos,
                 test::readError(mixed).c_str());
    }
};

QTEST_GUILESS_MAIN(ClockChangesTest)
#include "test_clock_changes.moc"
