// SPDX-License-Identifier: GPL-3.0-or-later
// The file types the package declares (packaging/accelcal-mime.xml), as a file manager
// sees them: compiled by shared-mime-info's own update-mime-database into a private
// database, then asked through Qt's QMimeDatabase (KDE's file managers use it) for
// real recordings of ../shared/data under neutral names, so only their content can
// tell. The negative cases (an old GENEA file, the Activinsights Band, a plain zip, a
// CSV) must not be taken for recordings of the devices. The declared types and the
// desktop entry's must be the formats' table's (formats.h), and accelcal's own
// detection must give each real file the type the file manager gives it.
#include <QDir>
#include <QFile>
#include <QMimeDatabase>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <set>

#include "accelcal/formats.h"
#include "test_support.h"

class FileTypes : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString typeOf(const std::string& path, const QString& asName) {
        const QString copy = dir_.filePath("files/" + asName);
        QFile::remove(copy);
        if (!QFile::copy(QString::fromStdString(path), copy)) return "(copy failed)";
        return QMimeDatabase().mimeTypeForFile(copy, QMimeDatabase::MatchDefault).name();
    }

private slots:
    void initTestCase() {
        const QString update = QStandardPaths::findExecutable("update-mime-database");
        if (update.isEmpty()) QSKIP("needs update-mime-database (shared-mime-info)");
        const QString system = "/usr/share/mime/packages/freedesktop.org.xml";
        if (!QFile::exists(system)) QSKIP("needs shared-mime-info's freedesktop.org.xml");
        QVERIFY(QDir(dir_.path()).mkpath("share/mime/packages"));
        QVERIFY(QDir(dir_.path()).mkpath("files"));
        QVERIFY(QFile::copy(system, dir_.filePath("share/mime/packages/freedesktop.org.xml")));
        QVERIFY(QFile::copy(QStringLiteral(ACCELCAL_SOURCE_DIR "/packaging/accelcal-mime.xml"),
                            dir_.filePath("share/mime/packages/accelcal.xml")));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_DATA_DIRS",
                   dir_.filePath("share"));  // else it notes the folder is not searched
        p.setProcessEnvironment(env);
        p.start(update, {dir_.filePath("share/mime")});
        QVERIFY(p.waitForFinished(60000));
        const QByteArray complaints = p.readAllStandardError();
        QVERIFY2(p.exitCode() == 0 && complaints.isEmpty(), complaints.constData());
        // Before the first QMimeDatabase: only this database.
        qputenv("XDG_DATA_DIRS", dir_.filePath("share").toUtf8());
        qputenv("XDG_DATA_HOME", dir_.filePath("nowhere").toUtf8());
    }

    void devicesByContent_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("type");
        QTest::newRow("AX3") << "data/cwa/ax3_testfile.cwa"
                             << "application/x-axivity-cwa";
        QTest::newRow("AX6") << "data/cwa/skdh_ax6_sample.cwa"
                             << "application/x-axivity-cwa";
        QTest::newRow("GENEActiv CRLF") << "data/geneactiv/GENEActiv_testfile.bin"
                                        << "application/x-geneactiv-bin";
        QTest::newRow("GENEActiv LF") << "data/geneactiv/skdh_gnactv_sample.bin"
                                      << "application/x-geneactiv-bin";
        // .gt3x archives begin with different entries.
        QTest::newRow("gt3x log.bin") << "data/gt3x/GGIR_actigraph_testfile.gt3x"
                                      << "application/x-actigraph-gt3x";
        QTest::newRow("gt3x activity.bin") << "data/gt3x/nhanes_sample_v1.gt3x"
                                           << "application/x-actigraph-gt3x";
        QTest::newRow("gt3x epoch.bin") << "data/gt3x/skdh_gt3x_sample.gt3x"
                                        << "application/x-actigraph-gt3x";
        QTest::newRow("gt3x autorun.inf") << "data/gt3x/pygt3x_neo_v1.gt3x"
                                          << "application/x-actigraph-gt3x";
    }
    void devicesByContent() {
        QFETCH(QString, file);
        QFETCH(QString, type);
        ACCELCAL_SHARED_FILE(path, file.toStdString());
        QCOMPARE(typeOf(path, "recording.dat"), type);
        QCOMPARE(QString::fromStdString(accelcal::detectFormat(path).mimeType), type);
    }

    void theDeclaredTypesAreTheFormatsTable() {
        // The device types: each format's own type, with globs only of its extensions.
        std::set<QString> tableTypes, declaredTypes;
        for (const accelcal::RecordingFormat& f : accelcal::recordingFormats())
            if (f.mimeType != "text/csv") tableTypes.insert(QString::fromStdString(f.mimeType));
        QFile xml(QStringLiteral(ACCELCAL_SOURCE_DIR "/packaging/accelcal-mime.xml"));
        QVERIFY(xml.open(QIODevice::ReadOnly));
        QXmlStreamReader r(&xml);
        QString type;
        while (!r.atEnd()) {
            if (r.readNext() != QXmlStreamReader::StartElement) continue;
            if (r.name() == QLatin1String("mime-type")) {
                type = r.attributes().value("type").toString();
                declaredTypes.insert(type);
            } else if (r.name() == QLatin1String("glob")) {
                const QString pattern = r.attributes().value("pattern").toString();
                bool ownExtension = false;
                for (const accelcal::RecordingFormat& f : accelcal::recordingFormats())
                    for (const std::string& e : f.extensions)
                        ownExtension |= f.mimeType == type.toStdString() &&
                                        pattern == "*." + QString::fromStdString(e);
                QVERIFY2(ownExtension, qPrintable(type + " declares " + pattern +
                                                  ", not an extension of its format"));
            }
        }
        QVERIFY2(!r.hasError(), qPrintable(r.errorString()));
        QVERIFY(declaredTypes == tableTypes);
        // The desktop entry offers accelcal for every format's type, CSV included.
        std::set<QString> offered, all;
        for (const accelcal::RecordingFormat& f : accelcal::recordingFormats())
            all.insert(QString::fromStdString(f.mimeType));
        QFile desktop(
            QStringLiteral(ACCELCAL_SOURCE_DIR "/packaging/org.accelcal.accelcal.desktop"));
        QVERIFY(desktop.open(QIODevice::ReadOnly | QIODevice::Text));
        while (!desktop.atEnd()) {
            const QString line = QString::fromUtf8(desktop.readLine()).trimmed();
            if (line.startsWith("MimeType="))
                for (const QString& t : line.mid(9).split(';', Qt::SkipEmptyParts))
                    offered.insert(t);
        }
        QVERIFY(offered == all);
    }

    void devicesByName() {
        ACCELCAL_SHARED_FILE(cwa, "data/cwa/ax3_testfile.cwa");
        QCOMPARE(typeOf(cwa, "participant-07.cwa"), QString("application/x-axivity-cwa"));
        ACCELCAL_SHARED_FILE(gt3x, "data/gt3x/nhanes_sample_v1.gt3x");
        QCOMPARE(typeOf(gt3x, "participant-07.gt3x"), QString("application/x-actigraph-gt3x"));
    }

    void otherFilesAreNotRecordings_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("asName");
        QTest::newRow("old GENEA") << "data/geneactiv/NOT_GENEActiv_old_genea_testfile.bin"
                                   << "old.bin";
        QTest::newRow("Activinsights Band")
            << "data/geneactiv/GENEAcore_Not_a_GENEActiv_bin_file.bin"
            << "band.bin";
        QTest::newRow("CSV") << "data/csv/GGIR_ax3_testfile_unix_timestamps.csv"
                             << "data.dat";
    }
    void otherFilesAreNotRecordings() {
        QFETCH(QString, file);
        QFETCH(QString, asName);
        ACCELCAL_SHARED_FILE(path, file.toStdString());
        const QString type = typeOf(path, asName);
        QVERIFY2(!type.startsWith("application/x-axivity") &&
                     !type.startsWith("application/x-geneactiv") &&
                     !type.startsWith("application/x-actigraph"),
                 qPrintable(type));
    }

    void aPlainZipIsNotAGt3x() {
        // A zip's local file header (30 bytes, then the entry's name) for "notes.txt".
        QByteArray zip("PK\x03\x04", 4);
        zip += QByteArray(22, '\0');
        zip += QByteArray("\x09\x00\x00\x00", 4);
        zip += "notes.txt";
        zip += "not a recording\n";
        const QString path = dir_.filePath("files/plain.dat");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(zip) == zip.size());
        f.close();
        QCOMPARE(QMimeDatabase().mimeTypeForFile(path).name(), QString("application/zip"));
    }
};

QTEST_GUILESS_MAIN(FileTypes)
#include "test_file_types.moc"
