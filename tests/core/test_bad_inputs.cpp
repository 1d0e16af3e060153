// SPDX-License-Identifier: GPL-3.0-or-later
// The bad-input corpus: real recordings from ../shared/data damaged the ways files are
// damaged in the field (a cable pulled mid-download, an old disk, a device that died),
// and files that are not recordings at all. Each must give either samples that keep
// every promise of recording.h or one clear Error that names the file; never a crash,
// a hang, another exception, or garbage. The damaged copies are made here, in a
// scratch folder; the shared files are only read.
#include <QtTest>

#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>

#include "accelcal/error.h"
#include "accelcal/readers.h"
#include "reader_promises.h"
#include "test_support.h"

using namespace accelcal;

namespace {

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// What reading a file gave: samples (and whether they keep recording.h's promises),
/// or the Error's message.
struct Outcome {
    bool refused = false;
    std::string error;
    std::size_t samples = 0;
    std::string broken;  // the first broken promise, "" when none
    std::vector<std::string> notes;
};

Outcome readOutcome(const std::string& path) {
    Outcome o;
    try {
        auto reader = openRecording(path);
        const test::ReadToTheEnd read = test::readToTheEnd(*reader);
        o.samples = read.samples;
        o.broken = read.broken;
        o.notes = reader->info().notes;
    } catch (const accelcal::Error& e) {
        o.refused = true;
        o.error = e.what();
        if (e.file() != path || e.problem().empty())
            o.broken = "the error does not name the file and the problem";
    }
    return o;
}

bool anyNoteHas(const Outcome& o, const char* text) {
    for (const std::string& n : o.notes)
        if (n.find(text) != std::string::npos) return true;
    return false;
}

/// The entries of a zip (a .gt3x), and a new zip made from edited entries.
std::map<std::string, std::string> zipEntries(const std::string& path) {
    std::map<std::string, std::string> entries;
    int error = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &error);
    if (!z) return entries;
    for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
        zip_stat_t st;
        zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st);
        std::string bytes(st.size, '\0');
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        bytes.resize(static_cast<std::size_t>(
            std::max<zip_int64_t>(0, zip_fread(f, bytes.data(), bytes.size()))));
        zip_fclose(f);
        entries[st.name] = bytes;
    }
    zip_close(z);
    return entries;
}

void writeZip(const std::string& path, const std::map<std::string, std::string>& entries) {
    int error = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    for (const auto& [name, bytes] : entries)
        zip_file_add(z, name.c_str(), zip_source_buffer(z, bytes.data(), bytes.size(), 0),
                     ZIP_FL_OVERWRITE);
    zip_close(z);
}

// A .cwa: a 1024-byte header, then 512-byte blocks whose 16-bit words sum to zero.
constexpr std::size_t kCwaHeader = 1024, kCwaBlock = 512;

}  // namespace

class BadInputsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    int damagedFiles_ = 0;

    std::string scratch(const QString& name) { return dir_.filePath(name).toStdString(); }

    /// Writes bytes as a damaged copy and reads it; fails the test on a broken promise.
    Outcome damaged(const QString& name, const std::string& bytes) {
        const std::string path = scratch(name);
        writeBytes(path, bytes);
        ++damagedFiles_;
        return readOutcome(path);
    }

    // One real file of each format.
    void addOriginals() {
        QTest::addColumn<QString>("relative");
        QTest::newRow("csv") << "data/csv/GGIR_ax6_testfile_formatted_timestamps.csv";
        QTest::newRow("cwa") << "data/cwa/ax3_testfile.cwa";
        QTest::newRow("bin") << "data/geneactiv/GENEActiv_testfile.bin";
        QTest::newRow("gt3x") << "data/gt3x/GGIR_actigraph_testfile.gt3x";
        QTest::newRow("actilife-csv") << "data/actigraph_csv/AGread_exampleRAW.csv";
        QTest::newRow("csv.gz") << "data/actigraph_csv/readgt3x_TAS1H30182785_2019-09-17.csv.gz";
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }
    void cleanupTestCase() { qInfo("%d damaged files read", damagedFiles_); }

    // Cut at the first bytes, around every header boundary and at 60 places through the
    // file: each cut either reads (no more samples than the whole file) or is refused.
    void truncatedAtManyOffsets_data() { addOriginals(); }
    void truncatedAtManyOffsets() {
        QFETCH(QString, relative);
        ACCELCAL_SHARED_FILE(path, relative.toStdString());
        const std::string bytes = readBytes(path);
        const Outcome whole = readOutcome(path);
        QVERIFY2(!whole.refused, whole.error.c_str());
        std::set<std::size_t> cuts = {0,   1,   2,   3,    4,    5,    8,    16,  100,
                                      511, 512, 513, 1023, 1024, 1025, 1536, 2048};
        for (int i = 1; i < 60; ++i)
            cuts.insert(bytes.size() * i / 60);
        cuts.insert(bytes.size() - 1);
        int refused = 0, read = 0;
        for (std::size_t cut : cuts) {
            if (cut >= bytes.size()) continue;
            const Outcome o =
                damaged(QString("cut-%1-%2").arg(cut).arg(QFileInfo(relative).fileName()),
                        bytes.substr(0, cut));
            QVERIFY2(o.broken.empty(),
                     qPrintable(
                         QString("cut at %1: %2").arg(cut).arg(QString::fromStdString(o.broken))));
            QVERIFY2(o.samples <= whole.samples,
                     qPrintable(QString("cut at %1 gave more samples").arg(cut)));
            o.refused ? ++refused : ++read;
            if (o.refused && std::getenv("ACCELCAL_SHOW_REFUSALS"))
                qInfo("cut at %zu: %s", cut, o.error.c_str());
            if (cut == 0) QVERIFY2(o.error.find("empty") != std::string::npos, o.error.c_str());
        }
        qInfo("%s: %d cuts read, %d refused", qPrintable(relative), read, refused);
        QVERIFY(refused > 0);
        // A cut recording is what a dead battery leaves: the samples before the cut count
        // (a zip cannot be read without its end, and gzip's end is its checksum).
        if (!relative.endsWith(".gt3x")) QVERIFY(read > 0);
    }

    // A text recording cut in the middle of a line: the rows before it are read, and
    // the cut is reported; the same for gzip data cut short.
    void csvCutMidLineKeepsTheRowsBefore() {
        ACCELCAL_SHARED_FILE(path, "data/csv/GGIR_ax3_testfile_unix_timestamps.csv");
        const std::string bytes = readBytes(path);
        const std::size_t lineStart = bytes.find('\n', bytes.size() / 2) + 1;
        const Outcome whole = readOutcome(path);
        const Outcome whole2 = damaged("whole.csv", bytes.substr(0, lineStart));
        const Outcome cut = damaged("mid-line.csv", bytes.substr(0, lineStart + 9));
        QVERIFY2(!cut.refused, cut.error.c_str());
        QCOMPARE(cut.samples, whole2.samples);
        QVERIFY(cut.samples < whole.samples);
        QVERIFY(anyNoteHas(cut, "is cut short, without a line end: it was ignored"));
        // A last line that is whole but has no line end is read.
        const Outcome unterminated = damaged("no-last-newline.csv", bytes.substr(0, lineStart - 1));
        QCOMPARE(unterminated.samples, whole2.samples);
        QVERIFY(unterminated.notes.empty() || !anyNoteHas(unterminated, "cut short"));

        ACCELCAL_SHARED_FILE(gz, "data/actigraph_csv/readgt3x_TAS1H30182785_2019-09-17.csv.gz");
        const std::string packed = readBytes(gz);
        const Outcome half = damaged("half.csv.gz", packed.substr(0, packed.size() / 2));
        QVERIFY2(!half.refused, half.error.c_str());
        QVERIFY(half.samples > 0 && half.samples < readOutcome(gz).samples);
        QVERIFY(anyNoteHas(half, "The gzip data end early"));
    }

    // A .gt3x cut inside its log (the zip whole, the device's log not): the records
    // before the cut read, and the cut record is reported.
    void gt3xLogCutShort() {
        ACCELCAL_SHARED_FILE(path, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        auto entries = zipEntries(path);
        QVERIFY(entries.count("log.bin"));
        const std::string log = entries["log.bin"];
        const Outcome whole = readOutcome(path);
        for (int i = 1; i < 40; ++i) {
            const std::size_t cut = log.size() * i / 40 + 3;
            const bool onABoundary =
                log[cut] == 0x1E;  // the next record would begin there: nothing is cut
            entries["log.bin"] = log.substr(0, cut);
            writeZip(scratch("log-cut.gt3x"), entries);
            ++damagedFiles_;
            const Outcome o = readOutcome(scratch("log-cut.gt3x"));
            QVERIFY2(o.broken.empty(), o.broken.c_str());
            QVERIFY(o.samples <= whole.samples);
            if (!o.refused && !onABoundary)
                QVERIFY2(anyNoteHas(o, "cut record"),
                         qPrintable(QString("cut at %1 of %2 not reported; notes: %3")
                                        .arg(cut)
                                        .arg(log.size())
                                        .arg(QString::fromStdString(
                                            o.notes.empty() ? "" : o.notes.front()))));
        }
    }

    // 512 zero bytes at 25 places: a zeroed .cwa block fails its checksum and is skipped;
    // elsewhere the reader reads around the damage or refuses the file.
    void zeroedBlocks_data() { addOriginals(); }
    void zeroedBlocks() {
        QFETCH(QString, relative);
        ACCELCAL_SHARED_FILE(path, relative.toStdString());
        const std::string bytes = readBytes(path);
        for (int i = 0; i < 25; ++i) {
            std::string copy = bytes;
            const std::size_t at = copy.size() * i / 25;
            std::fill(copy.begin() + at, copy.begin() + std::min(copy.size(), at + 512), '\0');
            const Outcome o =
                damaged(QString("zero-%1-%2").arg(at).arg(QFileInfo(relative).fileName()), copy);
            QVERIFY2(o.broken.empty(),
                     qPrintable(
                         QString("zeros at %1: %2").arg(at).arg(QString::fromStdString(o.broken))));
        }
    }

    void cwaZeroedBlockIsSkippedAndCounted() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile.cwa");
        std::string bytes = readBytes(path);
        const std::size_t block7 = kCwaHeader + 7 * kCwaBlock;
        std::fill(bytes.begin() + block7, bytes.begin() + block7 + kCwaBlock, '\0');
        const Outcome o = damaged("zeroed-block.cwa", bytes);
        QVERIFY2(!o.refused, o.error.c_str());
        QCOMPARE(o.samples, readOutcome(path).samples - 120);  // one block of 120 samples
        QVERIFY(anyNoteHas(o, "1 blank blocks (all zeros or erased) between data blocks"));
    }

    // One checksum off by one: that block (.cwa) or record (.gt3x) alone is dropped.
    void checksumOffByOne() {
        ACCELCAL_SHARED_FILE(cwa, "data/cwa/ax3_testfile.cwa");
        std::string bytes = readBytes(cwa);
        const std::size_t block = kCwaHeader + 20 * kCwaBlock;
        bytes[block + 510] = static_cast<char>(static_cast<unsigned char>(bytes[block + 510]) + 1);
        const Outcome c = damaged("checksum.cwa", bytes);
        QCOMPARE(c.samples, readOutcome(cwa).samples - 120);
        QVERIFY(anyNoteHas(c, "checksum"));

        ACCELCAL_SHARED_FILE(gt3x, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        auto entries = zipEntries(gt3x);
        std::string& log = entries["log.bin"];
        // Records: 0x1E, type, 4-byte time, 2-byte size, payload, checksum. The second
        // activity record's checksum byte:
        std::size_t at = 0;
        int activity = 0;
        while (at + 8 <= log.size()) {
            const std::size_t size = static_cast<unsigned char>(log[at + 6]) |
                                     (static_cast<unsigned char>(log[at + 7]) << 8);
            if (log[at + 1] == 0x00 && ++activity == 2) break;
            at += 8 + size + 1;
        }
        QVERIFY(activity == 2);
        const std::size_t size = static_cast<unsigned char>(log[at + 6]) |
                                 (static_cast<unsigned char>(log[at + 7]) << 8);
        log[at + 8 + size] = static_cast<char>(static_cast<unsigned char>(log[at + 8 + size]) + 1);
        writeZip(scratch("checksum.gt3x"), entries);
        const Outcome g = readOutcome(scratch("checksum.gt3x"));
        QVERIFY2(!g.refused, g.error.c_str());
        QVERIFY(anyNoteHas(g, "failed their checksum"));
        QVERIFY(g.samples <= readOutcome(gt3x).samples);
    }

    // The first bytes say what a file is; change them and it is no longer that.
    void wrongMagic() {
        ACCELCAL_SHARED_FILE(cwa, "data/cwa/ax3_testfile.cwa");
        std::string bytes = readBytes(cwa);
        bytes[1] = 'X';
        Outcome o = damaged("magic.cwa", bytes);
        QVERIFY2(o.refused && o.error.find("not a recording accelcal knows") != std::string::npos,
                 o.error.c_str());

        ACCELCAL_SHARED_FILE(bin, "data/geneactiv/GENEActiv_testfile.bin");
        bytes = readBytes(bin);
        bytes.replace(0, 15, "Device Idintity");
        o = damaged("magic.bin", bytes);
        QVERIFY2(o.refused, "a .bin without its first line is not read as one");

        ACCELCAL_SHARED_FILE(gt3x, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        bytes = readBytes(gt3x);
        bytes[2] = 9;
        o = damaged("magic.gt3x", bytes);
        QVERIFY2(o.refused && o.error.find("not a recording accelcal knows") != std::string::npos,
                 o.error.c_str());
    }

    void gt3xMissingEntries() {
        ACCELCAL_SHARED_FILE(path, "data/gt3x/GGIR_actigraph_testfile.gt3x");
        auto entries = zipEntries(path);
        auto noInfo = entries;
        noInfo.erase("info.txt");
        writeZip(scratch("no-info.gt3x"), noInfo);
        Outcome o = readOutcome(scratch("no-info.gt3x"));
        QVERIFY2(o.error.find("has no info.txt") != std::string::npos, o.error.c_str());
        auto noLog = entries;
        noLog.erase("log.bin");
        writeZip(scratch("no-log.gt3x"), noLog);
        o = readOutcome(scratch("no-log.gt3x"));
        QVERIFY2(o.error.find("neither log.bin nor activity.bin") != std::string::npos,
                 o.error.c_str());
        writeZip(scratch("empty-zip.gt3x"), {{"readme.txt", "nothing"}});
        o = readOutcome(scratch("empty-zip.gt3x"));
        QVERIFY2(o.error.find("has no info.txt") != std::string::npos, o.error.c_str());
    }

    // Header values no device writes: absurd counts and rates are refused or ignored,
    // never trusted for an allocation or a loop.
    void enormousHeaderValues_data() {
        QTest::addColumn<QString>("relative");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QString>("value");
        QTest::addColumn<QString>("expected");  // "" when the file reads
        const QString bin = "data/geneactiv/GENEActiv_testfile.bin";
        QTest::newRow("bin pages") << bin << "Number of Pages"
                                   << "99999999999999999999"
                                   << "";
        QTest::newRow("bin rate huge") << bin << "Measurement Frequency"
                                       << "1e300 Hz"
                                       << "not a rate";
        QTest::newRow("bin rate zero") << bin << "Measurement Frequency"
                                       << "0 Hz"
                                       << "not a rate";
        QTest::newRow("bin gain") << bin << "x gain"
                                  << "1e-300"
                                  << "not plausible";
        QTest::newRow("bin offset") << bin << "y offset"
                                    << "1e300"
                                    << "not plausible";
        const QString gt3x = "data/gt3x/GGIR_actigraph_testfile.gt3x";
        QTest::newRow("gt3x rate huge") << gt3x << "Sample Rate"
                                        << "4000000000"
                                        << "not a rate";
        QTest::newRow("gt3x rate zero") << gt3x << "Sample Rate"
                                        << "0"
                                        << "not a rate";
        QTest::newRow("gt3x scale") << gt3x << "Acceleration Scale"
                                    << "1e-300"
                                    << "";
    }
    void enormousHeaderValues() {
        QFETCH(QString, relative);
        QFETCH(QString, key);
        QFETCH(QString, value);
        QFETCH(QString, expected);
        ACCELCAL_SHARED_FILE(path, relative.toStdString());
        const bool zip = relative.endsWith(".gt3x");
        auto entries =
            zip ? zipEntries(path) : std::map<std::string, std::string>{{"", readBytes(path)}};
        std::string& text = entries[zip ? "info.txt" : ""];
        const std::string k = key.toStdString() + ":";
        const std::size_t at = text.find(k);
        QVERIFY2(at != std::string::npos, qPrintable(key));
        const std::size_t end = text.find_first_of("\r\n", at);
        text.replace(at, end - at, k + value.toStdString());
        const std::string name = "header" + std::string(zip ? ".gt3x" : ".bin");
        zip ? writeZip(scratch(QString::fromStdString(name)), entries)
            : writeBytes(scratch(QString::fromStdString(name)), text);
        ++damagedFiles_;
        const Outcome o = readOutcome(scratch(QString::fromStdString(name)));
        QVERIFY2(o.broken.empty(), o.broken.c_str());
        if (expected.isEmpty())
            QVERIFY2(!o.refused, o.error.c_str());
        else
            QVERIFY2(o.refused && o.error.find(expected.toStdString()) != std::string::npos,
                     o.error.c_str());
    }

    // Values and times no recording holds.
    void impossibleValues_data() {
        QTest::addColumn<QString>("row");
        QTest::addColumn<QString>("expected");
        QTest::newRow("NaN") << "1551178507.00,NaN,0.1,0.9"
                             << "column 2 holds 'NaN', which is not a finite number";
        QTest::newRow("nan") << "1551178507.00,0.1,nan,0.9"
                             << "column 3 holds 'nan', which is not a finite";
        QTest::newRow("Inf") << "1551178507.00,0.1,0.1,Inf"
                             << "column 4 holds 'Inf', which is not a finite";
        QTest::newRow("-inf") << "1551178507.00,-inf,0.1,0.9"
                              << "holds '-inf', which is not a finite";
        QTest::newRow("overflow") << "1551178507.00,1e999,0.1,0.9"
                                  << "holds '1e999', which is not a finite";
        QTest::newRow("time NaN") << "NaN,0.1,0.1,0.9"
                                  << "column 1 holds 'NaN'";
        QTest::newRow("time overflow") << "1e999,0.1,0.1,0.9"
                                       << "column 1 holds '1e999'";
        QTest::newRow("time backwards") << "1551178500.00,0.1,0.1,0.9"
                                        << "time goes backwards";
        QTest::newRow("huge value") << "1551178507.00,1e+30,0.1,0.9"
                                    << "1e+30 is not a plausible acceleration";
    }
    void impossibleValues() {
        QFETCH(QString, row);
        QFETCH(QString, expected);
        std::string text;
        for (int i = 0; i < 20; ++i)
            text += QString("%1,0.01,-0.02,0.98\n")
                        .arg(1551178505.0 + 0.1 * i, 0, 'f', 2)
                        .toStdString();
        text += row.toStdString() + "\n";
        const Outcome o = damaged("values.csv", text);
        QVERIFY2(o.broken.empty(), o.broken.c_str());
        QVERIFY2(o.refused && o.error.find(expected.toStdString()) != std::string::npos,
                 o.error.c_str());
        QVERIFY2(o.error.find("line 21") != std::string::npos, o.error.c_str());
    }

    // .cwa blocks out of order (a copy put together wrongly): samples still come in
    // time order, or the file is refused.
    void cwaBlocksOutOfOrder() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile.cwa");
        std::string bytes = readBytes(path);
        const std::size_t a = kCwaHeader + 30 * kCwaBlock, b = kCwaHeader + 90 * kCwaBlock;
        std::string blockA = bytes.substr(a, kCwaBlock);
        bytes.replace(a, kCwaBlock, bytes.substr(b, kCwaBlock));
        bytes.replace(b, kCwaBlock, blockA);
        const Outcome o = damaged("swapped.cwa", bytes);
        QVERIFY2(o.broken.empty(), o.broken.c_str());
        QVERIFY2(!o.refused, o.error.c_str());
    }

    void emptyFilesWhateverTheirName() {
        for (const char* name :
             {"empty.csv", "empty.cwa", "empty.bin", "empty.gt3x", "empty.csv.gz", "empty"}) {
            const Outcome o = damaged(name, "");
            QVERIFY2(o.refused && o.error.find("the file is empty") != std::string::npos,
                     o.error.c_str());
        }
    }

    void folderGivenAsAFile() {
        const std::string folder = scratch("folder.cwa");
        QVERIFY(QDir().mkpath(QString::fromStdString(folder)));
        const Outcome o = readOutcome(folder);
        QVERIFY2(o.refused && o.error.find("folder") != std::string::npos, o.error.c_str());
        QVERIFY(o.broken.empty());
    }

    // Root reads anything, so the read is tried by a child that has given root up.
    void fileWithoutReadPermission() {
        ACCELCAL_SHARED_FILE(path, "data/cwa/ax3_testfile.cwa");
        const std::string locked = scratch("locked.cwa");
        writeBytes(locked, readBytes(path));
        QVERIFY(QFile::setPermissions(QString::fromStdString(locked), QFileDevice::WriteOwner));
        // The folder may be entered by anyone: it is the file that is locked.
        QVERIFY(
            QFile::setPermissions(dir_.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                   QFileDevice::ExeOwner | QFileDevice::ExeOther));
        int pipeFds[2];
        QVERIFY(::pipe(pipeFds) == 0);
        const pid_t child = ::fork();
        if (child == 0) {
            ::close(pipeFds[0]);
            if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
            const std::string message = readOutcome(locked).error;
            const ssize_t written = ::write(pipeFds[1], message.data(), message.size());
            ::_exit(written == static_cast<ssize_t>(message.size()) ? 0 : 4);
        }
        ::close(pipeFds[1]);
        std::string message;
        char buffer[512];
        for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;)
            message.append(buffer, n);
        ::close(pipeFds[0]);
        int status = 0;
        ::waitpid(child, &status, 0);
        QVERIFY2(WIFEXITED(status) && WEXITSTATUS(status) == 0,
                 "the child read the file and reported");
        QVERIFY2(message.find(locked) == 0 && message.find("ermission denied") != std::string::npos,
                 message.c_str());
    }
};

QTEST_APPLESS_MAIN(BadInputsTest)
#include "test_bad_inputs.moc"
