// SPDX-License-Identifier: GPL-3.0-or-later
// Small parts everything relies on: date-times, fixed-point numbers, the coefficient
// forms, atomic output files.
#include <QtTest>

#include <sys/resource.h>
#include <sys/stat.h>

#include <fast_float/fast_float.h>

#include <csignal>
#include <random>

#include "../../core/src/text/number_format.h"
#include "../../core/src/text/simple_decimal.h"
#include "accelcal/coefficients.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "test_support.h"

using namespace accelcal;

class TextAndFilesTest : public QObject {
    Q_OBJECT
private slots:
    void isoDateTimes() {
        auto t = parseIsoDateTime("2019-12-23 21:04:06.690");
        QVERIFY(t && !t->zoneOffsetS);
        QCOMPARE(t->decimals, 3);
        QVERIFY(std::fabs(t->seconds - 1577135046.69) < 1e-6);
        t = parseIsoDateTime("2019-12-23T21:04:06Z");
        QVERIFY(t && t->zoneOffsetS == 0);
        QCOMPARE(t->seconds, 1577135046.0);
        t = parseIsoDateTime("2019-12-23T22:04:06+01:00");
        QCOMPARE(t->seconds, 1577135046.0);
        t = parseIsoDateTime("2019-12-23T16:04:06-0500");
        QCOMPARE(t->seconds, 1577135046.0);
        t = parseIsoDateTime("2019-12-23 21:04");
        QCOMPARE(t->seconds, 1577135040.0);
        QVERIFY(!parseIsoDateTime("2019-13-23 21:04:06"));
        QVERIFY(!parseIsoDateTime("12/23/2019 21:04:06"));
        QVERIFY(!parseIsoDateTime("2019-12-23 21:04:06.690 garbage"));
        // Dates in a declared order, and GENEActiv's colon before the milliseconds.
        const double t0 = 1577135046.69;  // 2019-12-23 21:04:06.690
        QCOMPARE(parseDateTime("12/23/2019 21:04:06.690", DateOrder::MonthDayYear)->seconds, t0);
        QCOMPARE(parseDateTime("23.12.2019 21:04:06.690", DateOrder::DayMonthYear)->seconds, t0);
        QCOMPARE(parseDateTime("2019-12-23 21:04:06:690", DateOrder::YearMonthDay)->seconds, t0);
        QCOMPARE(parseDateTime("2019-12-23 21:04:06:690", DateOrder::YearMonthDay)->decimals, 3);
        const auto early = parseDateTime("6/5/2021 7:08:09:250", DateOrder::MonthDayYear);
        QVERIFY(early);
        QCOMPARE(early->seconds,
                 double(daysFromCivil(2021, 6, 5) * 86400 + 7 * 3600 + 8 * 60 + 9) + 0.25);
        QVERIFY(!parseDateTime("12/23/2019 21:04:06", DateOrder::DayMonthYear));     // month 23
        QVERIFY(!parseDateTime("12/23/19 21:04:06", DateOrder::MonthDayYear));       // 2-digit year
        QVERIFY(!parseDateTime("12/23-2019 21:04:06", DateOrder::MonthDayYear));     // mixed
        QVERIFY(!parseDateTime("2019-12-23 21:04:06:69", DateOrder::YearMonthDay));  // not ms
        QVERIFY(!parseDateTime("123/23/2019 21:04:06", DateOrder::MonthDayYear));
        QCOMPARE(formatIsoDateTime(1577135046.69, 3), std::string("2019-12-23 21:04:06.690"));
        QCOMPARE(formatIsoDateTime(1577135046.9996, 3), std::string("2019-12-23 21:04:07.000"));
        QCOMPARE(formatIsoDateTime(-1, 0), std::string("1969-12-31 23:59:59"));
        QCOMPARE(daysFromCivil(1970, 1, 1), std::int64_t(0));
        QCOMPARE(daysFromCivil(2000, 3, 1), std::int64_t(11017));
    }

    void fixedPointNumbers() {
        auto f = [](double v, int d) {
            std::string s;
            text::appendFixed(s, v, d);
            return s;
        };
        QCOMPARE(f(0.98765, 4), std::string("0.9877"));   // rounds
        QCOMPARE(f(-0.00004, 4), std::string("0.0000"));  // no "-0"
        QCOMPARE(f(-1.5, 0), std::string("-2"));
        QCOMPARE(f(1767571200.04, 2), std::string("1767571200.04"));
        QCOMPARE(f(12.0, 3), std::string("12.000"));
        QCOMPARE(f(std::nan(""), 2), std::string("NaN"));
    }

    // The fast decimal parser gives exactly what fast_float gives, or declines.
    void simpleDecimalsEqualFastFloat() {
        std::mt19937_64 rng(3);
        int parsed = 0;
        for (int i = 0; i < 200000; ++i) {
            std::string s;
            if (rng() % 2) s += '-';
            const int intDigits = int(rng() % 12), fracDigits = int(rng() % 10);
            for (int d = 0; d < intDigits; ++d)
                s += char('0' + rng() % 10);
            if (fracDigits || rng() % 2) s += '.';
            for (int d = 0; d < fracDigits; ++d)
                s += char('0' + rng() % 10);
            s += (rng() % 2) ? ",0.5,1\n" : "\n";
            // Also near the end of the buffer (no slack after the number).
            for (bool padded : {true, false}) {
                std::string buf = padded ? s + std::string(64, 'x') : s;
                const char* p = buf.data();
                double fast = 0, reference = 0;
                const bool ok = text::parseSimpleDecimal(p, buf.data() + buf.size(), '.', fast);
                auto r = fast_float::from_chars(buf.data(), buf.data() + buf.size(), reference);
                if (!ok) continue;
                ++parsed;
                QVERIFY2(r.ec == std::errc(), s.c_str());
                QVERIFY2(r.ptr == p, s.c_str());
                QVERIFY2(fast == reference, s.c_str());
            }
        }
        QVERIFY(parsed > 300000);
        const char* comma = "0,125;";
        double v = 0;
        QVERIFY(text::parseSimpleDecimal(comma, comma + 6, ',', v));
        QCOMPARE(v, 0.125);
    }

    void coefficientForms() {
        Coefficients c;
        c.offsetG = {0.01, -0.02, 0.03};
        c.scale = {1.01, 0.99, 1.02};
        c.temperatureCoefficientGPerC = {0.001, 0, -0.002};
        c.referenceTemperatureC = 30;
        const InterceptForm f = toInterceptForm(c);
        for (int a = 0; a < 3; ++a) {
            for (double raw : {-1.0, 0.3, 1.0})
                for (double t : {20.0, 35.0})
                    QVERIFY(std::fabs(c.apply(a, raw, t) - (f.interceptG[a] + f.slope[a] * raw +
                                                            f.slopeTGPerC[a] * t)) < 1e-12);
        }
        QVERIFY(Coefficients{}.isIdentity());
        QVERIFY(!c.isIdentity());
    }

    void outputFilesAppearWholeOrNotAtAll() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("out.json").toStdString();
        {
            OutputFile out(path);
            out.write("partial");
            QVERIFY(!QFileInfo::exists(QString::fromStdString(path)));
            // Destroyed without commit: nothing left behind, not even the temporary file.
        }
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 0);
        writeFileAtomically(path, "{}\n");
        QFile f(QString::fromStdString(path));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("{}\n"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);
        // A folder that does not exist: a clear error naming the file.
        try {
            writeFileAtomically(dir.filePath("no/such/folder/x.json").toStdString(), "x");
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("x.json") != std::string::npos);
        }
    }

    // Texts handed over are written behind, in order, among plain writes; gzip cuts its
    // members at fixed places in the text, so however the text is handed over, and on
    // however many threads it is compressed, the bytes are the same; gzip reads them back.
    void textsWrittenBehindKeepTheirOrder() {
        QTemporaryDir dir;
        std::string text;
        std::mt19937 random(7);
        while (text.size() < (9u << 20))  // more than two 4 MB members
            text += std::to_string(random()) + ",0.12345\n";
        const auto writeInPieces = [&](const std::string& path, std::size_t pieceBytes,
                                       int gzipThreads = 1) {
            OutputFile out(path, OutputFile::wantsGzip(path), gzipThreads);
            for (std::size_t at = 0; at < text.size(); at += pieceBytes) {
                std::string piece = out.takeBuffer();
                piece.assign(text, at, pieceBytes);
                if ((at / pieceBytes) % 3 == 2)
                    out.write(piece);  // a plain write between texts handed over
                else
                    out.handOver(std::move(piece));
            }
            out.commit();
        };
        const auto bytesOf = [](const std::string& path) {
            QFile f(QString::fromStdString(path));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const std::string plain = dir.filePath("plain.csv").toStdString();
        writeInPieces(plain, 1 << 20);
        QCOMPARE(bytesOf(plain), QByteArray::fromStdString(text));
        const std::string whole = dir.filePath("whole.csv.gz").toStdString();
        const std::string pieces = dir.filePath("pieces.csv.gz").toStdString();
        writeInPieces(whole, text.size());
        writeInPieces(pieces, 100000, 3);  // three members compressed at once
        QCOMPARE(bytesOf(pieces), bytesOf(whole));
        QProcess gunzip;
        gunzip.start("gzip", {"-dc", QString::fromStdString(pieces)});
        QVERIFY(gunzip.waitForFinished(60000));
        QCOMPARE(gunzip.exitCode(), 0);
        QCOMPARE(gunzip.readAllStandardOutput(), QByteArray::fromStdString(text));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 3);
    }

    // A write that fails behind the caller surfaces at the next hand-over or at commit,
    // naming the file and the system's reason; nothing is left behind.
    void aWriteThatFailsBehindIsReported() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("big.csv").toStdString();
        rlimit unlimited{};
        QVERIFY(getrlimit(RLIMIT_FSIZE, &unlimited) == 0);
        const auto previous = std::signal(SIGXFSZ, SIG_IGN);
        const rlimit small{1 << 20, unlimited.rlim_max};
        QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
        // One text (the failure can only come out of commit) and eight (out of a hand-over).
        QStringList messages;
        for (const int texts : {1, 8}) {
            try {
                OutputFile out(path);
                for (int i = 0; i < texts; ++i)
                    out.handOver(std::string(2 << 20, 'x'));
                out.commit();
                messages << "no error";
            } catch (const Error& e) {
                messages << QString::fromUtf8(e.what());
            }
        }
        QVERIFY(setrlimit(RLIMIT_FSIZE, &unlimited) == 0);
        std::signal(SIGXFSZ, previous);
        for (const QString& message : messages)
            QVERIFY2(message.contains("big.csv") && message.contains("File too large"),
                     qPrintable(message));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 0);
    }
};

QTEST_APPLESS_MAIN(TextAndFilesTest)
#include "test_text_and_files.moc"
