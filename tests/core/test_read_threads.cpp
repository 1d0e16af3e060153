// SPDX-License-Identifier: GPL-3.0-or-later
// Reading on several threads gives what one thread gives, byte for byte: the samples,
// the notes, the errors (their line numbers too) and the result JSON, in every format;
// and the corrected CSV formatted in pieces at once is the text one piece writes.
// And one real recording per format calibrates to its golden JSON, kept in
// tests/core/golden/: a speed-up that changed a result in its last digit shows here.
// After a change meant to alter results, ACCELCAL_WRITE_GOLDEN=1 rewrites them (then
// read the diff).
#include <QtTest>

#include <sched.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "accelcal/corrected_export.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "test_support.h"

using namespace accelcal;

namespace {

const int kThreadCounts[] = {1, 2, 8};

ReadOptions withThreads(int threads, ReadOptions read = {}) {
    read.threads = threads;
    return read;
}

// The result JSON with what depends on the machine left out: the folder and the version.
std::string resultJson(const std::string& path, int threads) {
    PipelineOptions options;
    options.read.threads = threads;
    nlohmann::ordered_json j =
        nlohmann::ordered_json::parse(resultToJson(calibrateFile(path, options)));
    j["file"] = std::filesystem::path(path).filename().string();
    j.erase("accelcal_version");
    return j.dump(1) + "\n";
}

// (memcmp may not be given the null data of an empty vector.)
bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Every sample and everything the reader said, one thread against each other count.
void compareReads(const std::string& path, const ReadOptions& read = {}) {
    const test::Recording one = test::readAllSamples(path, withThreads(1, read));
    QVERIFY(one.samples.size() > 0);
    for (int threads : kThreadCounts) {
        const test::Recording other = test::readAllSamples(path, withThreads(threads, read));
        QVERIFY2(sameBits(one.samples.timeS, other.samples.timeS), path.c_str());
        QVERIFY(sameBits(one.samples.x, other.samples.x));
        QVERIFY(sameBits(one.samples.y, other.samples.y));
        QVERIFY(sameBits(one.samples.z, other.samples.z));
        QVERIFY(sameBits(one.samples.temperatureC, other.samples.temperatureC));
        QCOMPARE(other.samples.clockRuns.size(), one.samples.clockRuns.size());
        for (std::size_t i = 0; i < one.samples.clockRuns.size(); ++i) {
            QCOMPARE(other.samples.clockRuns[i].first, one.samples.clockRuns[i].first);
            QCOMPARE(other.samples.clockRuns[i].writeOffsetS,
                     one.samples.clockRuns[i].writeOffsetS);
        }
        QCOMPARE(other.info.notes, one.info.notes);
        QCOMPARE(other.info.metadata, one.info.metadata);
        QCOMPARE(other.info.timeZone, one.info.timeZone);
    }
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A CSV of n rows at 50 Hz (time,x,y,z), a blank line after every 997th so that rows
// and lines differ; lines[k] is the text of line k + 1.
std::vector<std::string> csvLines(int n) {
    std::vector<std::string> lines = {"time,x,y,z"};
    for (int i = 0; i < n; ++i) {
        char row[96];
        std::snprintf(row, sizeof row, "%.2f,%.4f,%.4f,%.4f", 1767571200.0 + i * 0.02,
                      0.01 + 0.001 * (i % 7), -0.02, 0.99 + 0.001 * (i % 5));
        lines.push_back(row);
        if (i % 997 == 996) lines.push_back("");
    }
    return lines;
}

void writeLines(const std::string& path, const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& l : lines)
        text += l + "\n";
    test::writeText(path, text);
}

// The error of reading path on one thread; every other count must give the same.
std::string errorOnAnyThreads(const std::string& path, std::vector<std::string>& disagreements) {
    const std::string one = test::readError(path, withThreads(1));
    for (int threads : kThreadCounts) {
        const std::string other = test::readError(path, withThreads(threads));
        if (other != one)
            disagreements.push_back(std::to_string(threads) + " threads: " + other + " (1: " + one +
                                    ")");
    }
    return one;
}

}  // namespace

class ReadThreadsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) { return dir_.filePath(name).toStdString(); }

private slots:
    // One real recording per format (and the gzip and ActiLife forms of CSV).
    void realFilesMatchTheirGoldenResults_data() {
        QTest::addColumn<QString>("relative");
        for (const char* f :
             {"csv/GGIR_ax3_testfile_unix_timestamps.csv",
              "csv/GGIR_ax6_testfile_formatted_timestamps.csv",
              "actigraph_csv/AGread_TestID_LeftWrist_RAW.csv",
              "actigraph_csv/readgt3x_TAS1H30182785_2019-09-17.csv.gz", "cwa/ax6_testfile.cwa",
              "cwa/skdh_ax3_sample.cwa", "geneactiv/GENEAread_TESTfile.bin",
              "gt3x/GGIR_actigraph_testfile.gt3x", "gt3x/pygt3x_neo_v1.gt3x"})
            QTest::newRow(f) << QString(f);
    }
    void realFilesMatchTheirGoldenResults() {
        QFETCH(QString, relative);
        ACCELCAL_SHARED_FILE(path, "data/" + relative.toStdString());
        const std::string golden = std::string(ACCELCAL_GOLDEN_DIR) + "/" +
                                   std::filesystem::path(path).filename().string() + ".json";
        const std::string one = resultJson(path, 1);
        if (qEnvironmentVariableIsSet("ACCELCAL_WRITE_GOLDEN")) test::writeText(golden, one);
        QVERIFY2(std::filesystem::exists(golden), golden.c_str());
        QCOMPARE(one, slurp(golden));
        for (int threads : kThreadCounts)
            QCOMPARE(resultJson(path, threads), one);
        compareReads(path);
    }

    // By default, as many threads as the cores this process may use: a cluster job given
    // one core of a large node reads on one.
    void theDefaultCountIsTheCoresAllowed() {
        cpu_set_t before, one;
        QCOMPARE(sched_getaffinity(0, sizeof before, &before), 0);
        QCOMPARE(readThreads(ReadOptions{}), CPU_COUNT(&before));
        CPU_ZERO(&one);
        for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
            if (CPU_ISSET(cpu, &before)) {
                CPU_SET(cpu, &one);
                break;
            }
        QCOMPARE(sched_setaffinity(0, sizeof one, &one), 0);
        const int threads = readThreads(ReadOptions{});
        sched_setaffinity(0, sizeof before, &before);
        QCOMPARE(threads, 1);
        QCOMPARE(readThreads(withThreads(3)), 3);
    }

    // Simulated recordings long enough for many chunks, CSV blocks cut in several pieces.
    void simulatedRecordingsReadTheSameOnAnyThreads_data() {
        QTest::addColumn<QString>("format");
        for (const char* f : {"csv", "csv.gz", "cwa", "bin", "gt3x"})
            QTest::newRow(f) << QString(f);
    }
    void simulatedRecordingsReadTheSameOnAnyThreads() {
        QFETCH(QString, format);
        SimulationOptions o;
        o.days = 0.25;
        o.rateHz = 50;
        const std::string path = file(("sim." + format.toStdString()).c_str());
        if (format.startsWith("csv")) {
            writeSimulatedCsv(o, path);
            QVERIFY(std::filesystem::file_size(path) > (format == "csv" ? 20u << 20 : 4u << 20));
        } else {
            SimulatedRecording source(o);
            if (format == "cwa") test::writeCwa(source, path);
            if (format == "bin") test::writeGeneactivBin(source, path);
            if (format == "gt3x") test::writeGt3x(source, path);
        }
        compareReads(path);
        const std::string one = resultJson(path, 1);
        for (int threads : kThreadCounts)
            QCOMPARE(resultJson(path, threads), one);
    }

    // The pieces of a block are parsed apart and placed in order: an error in any piece
    // names its line, and the first problem in the file is the one reported.
    void csvErrorsNameTheirLineOnAnyThreads() {
        const std::vector<std::string> clean = csvLines(200000);  // 7 MB: two blocks
        QVERIFY(clean.size() > 200100);
        struct Case {
            std::vector<std::pair<std::size_t, std::string>> edits;  // line number, text
            std::string line, problem;                               // the error expected
        };
        const Case cases[] = {
            {{{30001, "1767571800.00,abc,-0.02,0.99"}}, "line 30001", "'abc' is not a number"},
            {{{90001, "1767571800.00,0.01,-0.02"}},
             "line 90001",
             "the line has 3 columns; 4 are needed"},
            {{{190001, "1767571200.00,0.01,-0.02,0.99"}}, "line 190001", "time goes backwards"},
            // A time going back in one piece before a broken value in a later one, and
            // the other way round: the earlier line is reported.
            {{{40001, "1767571200.00,0.01,-0.02,0.99"}, {80001, "x,0.01,-0.02,0.99"}},
             "line 40001",
             "time goes backwards"},
            {{{40001, "1767571900.00,zz,-0.02,0.99"}, {80001, "1767571200.00,0.01,-0.02,0.99"}},
             "line 40001",
             "'zz' is not a number"},
        };
        int n = 0;
        for (const Case& c : cases) {
            std::vector<std::string> lines = clean;
            for (const auto& [line, text] : c.edits)
                lines[line - 1] = text;
            const std::string path = file(("broken-" + std::to_string(n++) + ".csv").c_str());
            writeLines(path, lines);
            std::vector<std::string> disagreements;
            const std::string error = errorOnAnyThreads(path, disagreements);
            QVERIFY2(disagreements.empty(),
                     disagreements.empty() ? "" : disagreements.front().c_str());
            QVERIFY2(error.find(c.line + ":") != std::string::npos &&
                         error.find(c.problem) != std::string::npos,
                     (error + " | expected " + c.line + ": " + c.problem).c_str());
        }
    }

    // What is carried from row to row: generated times (no time column), a local clock
    // going back an hour in the middle of a block, UTC offsets changing, ActiLife's
    // zero rows dropped.
    void csvStateCarriedAcrossPieces() {
        std::vector<std::string> generated = {"x,y,z"};
        for (int i = 0; i < 150000; ++i)
            generated.push_back(i % 3 ? "0.0100,-0.0200,0.9900" : "0.0110,-0.0200,0.9910");
        writeLines(file("generated.csv"), generated);
        ReadOptions noTimes;
        noTimes.columns.noTime = true;
        noTimes.rateHz = 50;
        compareReads(file("generated.csv"), noTimes);

        std::vector<std::string> folding = {"time,x,y,z"}, zoned = {"time,x,y,z"};
        // Times of the day written from whole milliseconds, so no rounding makes a 60th second.
        auto timeOfDay = [](long long ms, char* out, std::size_t size) {
            std::snprintf(out, size, "%02lld:%02lld:%02lld.%03lld", ms / 3600000, ms / 60000 % 60,
                          ms / 1000 % 60, ms % 1000);
        };
        for (int i = 0; i < 150000; ++i) {
            // 10 Hz from 01:30 local; at row 60000 (03:10) the clock goes back to 02:10.
            char time[32], row[128];
            timeOfDay(5400000LL + i * 100LL - (i >= 60000 ? 3600000 : 0), time, sizeof time);
            std::snprintf(row, sizeof row, "2026-10-25 %s,0.01,-0.02,0.99", time);
            folding.push_back(row);
            // The same steps written with their UTC offsets: +02:00, then +01:00.
            const bool summer = i < 60000;
            timeOfDay(5400000LL + i * 100LL + (summer ? 0 : -3600000), time, sizeof time);
            std::snprintf(row, sizeof row, "2026-10-25T%s%s,0.01,-0.02,0.99", time,
                          summer ? "+02:00" : "+01:00");
            zoned.push_back(row);
        }
        writeLines(file("folding.csv"), folding);
        writeLines(file("zoned.csv"), zoned);
        // Written back in pieces at once: the same text, the clock's turns included.
        for (const char* name : {"folding.csv", "zoned.csv"}) {
            Coefficients c;
            c.offsetG = {0.01, -0.02, 0.03};
            c.scale = {1.01, 0.99, 1.002};
            std::string first;
            for (int threads : kThreadCounts) {
                auto reader = openRecording(file(name));
                const std::string out =
                    file((std::to_string(threads) + "-corrected-" + name).c_str());
                writeCorrected(*reader, c, out, {}, threads);
                if (first.empty()) first = slurp(out);
                QVERIFY2(slurp(out) == first, out.c_str());
            }
            QVERIFY(first.find(name[0] == 'z' ? "+01:00" : "02:10:00.000") != std::string::npos);
        }
        compareReads(file("folding.csv"));
        compareReads(file("zoned.csv"));
        QVERIFY(test::readAllSamples(file("folding.csv"), withThreads(8)).info.clockFoldShiftS ==
                3600);
        const test::Recording z = test::readAllSamples(file("zoned.csv"), withThreads(8));
        QVERIFY(z.samples.clockRuns.size() >= 2);
        QCOMPARE(z.samples.clockRuns.front().writeOffsetS, 7200);
        QCOMPARE(z.samples.clockRuns.back().writeOffsetS, 3600);

        // ActiLife's own header (from a real export) over rows with its zero fill.
        ACCELCAL_SHARED_FILE(actilife, "data/actigraph_csv/AGread_TestID_LeftWrist_RAW.csv");
        std::ifstream in(actilife);
        std::vector<std::string> lines;
        for (std::string line; lines.size() < 11 && std::getline(in, line);)
            lines.push_back(line);
        for (int i = 0; i < 200000; ++i)
            lines.push_back(i % 1000 < 40 ? "0,0,0"
                            : i % 2       ? "0.965,0.328,0.043"
                                          : "0.961,0.331,0.047");
        writeLines(file("actilife.csv"), lines);
        compareReads(file("actilife.csv"));
        const test::Recording r = test::readAllSamples(file("actilife.csv"), withThreads(8));
        QCOMPARE(r.info.format, std::string("actilife-csv"));
        QCOMPARE(r.samples.size(), std::size_t(200000 - 200 * 40));
    }
};

QTEST_GUILESS_MAIN(ReadThreadsTest)
#include "test_read_threads.moc"
