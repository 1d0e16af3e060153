// SPDX-License-Identifier: GPL-3.0-or-later
// The study view on what accelcal-cli calibrate --out wrote for simulated .cwa recordings
// (two of one device, two of another, one too short to calibrate, one whose fit is
// refused) and a result file
// that is not one: the table lists each with its figures, filters to the ones that need
// a look, one serial and a name, sorts numbers as numbers, draws the sphere glyph, and
// opens a row's recording in the main window with the options its result was made with.
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScatterSeries>
#include <QTableView>

#include "accelcal/findings.h"
#include "accelcal/simulate.h"
#include "accelcal/study.h"
#include "cli_runner.h"
#include "device_plot.h"
#include "device_writers.h"
#include "main_window.h"
#include "session.h"
#include "study_filter.h"
#include "study_model.h"
#include "study_window.h"
#include "test_support.h"
#include "time_chart_view.h"
#include "wait_idle.h"

using namespace accelcal;
using namespace accelcal::ui;

class StudyViewTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString results_;
    std::unique_ptr<MainWindow> window_;

    QString path(const QString& name) const { return dir_.filePath(name); }

    // A simulated recording as a .cwa of this device, starting `day` days after the default.
    QString record(const QString& name, unsigned device, double days, std::uint64_t seed,
                   double day = 0) {
        SimulationOptions o;
        o.days = days;
        o.rateHz = 25;
        o.seed = seed;
        o.startS += day * 86400;
        SimulatedRecording source(o);
        test::DeviceFileFaults faults;
        faults.cwaDeviceId = device;
        test::writeCwa(source, path(name).toStdString(), true, faults);
        return path(name);
    }

    StudyWindow* study() { return window_->studyWindow(); }

    bool waitIdle(int ms = 30000) { return test::waitUntilIdle(*window_->session(), ms); }

    static QByteArray readAll(const QString& file) {
        QFile f(file);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

    // The view's row showing this recording's file name, or -1.
    int rowOf(const QString& fileName) {
        const QAbstractItemModel* m = study()->table()->model();
        for (int r = 0; r < m->rowCount(); ++r)
            if (m->index(r, StudyModel::Recording).data().toString() == fileName) return r;
        return -1;
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("accelcal-tests");
        QSettings().clear();
        useRecordingClock();
        const QStringList recordings = {
            record("p01.cwa", 1001, 1.5, 1), record("p02.cwa", 1001, 1.5, 2, 20),
            record("p03.cwa", 1002, 1.5, 3, 5), record("p04-short.cwa", 1003, 0.01, 4)};
        results_ = path("results");
        // A threshold and window other than the defaults, to see them come back on open.
        const test::CliRun run =
            test::cli(QStringList{"calibrate", "-o", results_, "-q", "--threshold", "14",
                                  "--window", "12", "--still-points"} +
                      recordings);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        // Something named like a result that is not one: listed as unreadable, not a row.
        QFile bad(QDir(results_).filePath("stray.calibration.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"not\": \"a result\"}");
        bad.close();
        // One fitted but refused: an acceptance limit no fit meets (a second run, as a
        // study re-runs a few files with other options).
        const test::CliRun strict = test::cli({"calibrate", "-o", results_, "-q", "--accept-mg",
                                               "0.1", record("p05.cwa", 1002, 1.5, 5, 9)});
        QVERIFY2(strict.exitCode == 0, qPrintable(strict.err));
        window_ = std::make_unique<MainWindow>();
        window_->resize(1300, 740);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }

    void readsTheFolderInTheBackground() {
        QSignalSpy loaded(study(), &StudyWindow::loaded);
        window_->openStudy(results_);
        QVERIFY(study()->isVisible());
        QVERIFY(loaded.wait(30000));
        QCOMPARE(loaded.front().at(0).toBool(), true);
        QCOMPARE(study()->model()->rowCount(), 5);
        QCOMPARE(study()->model()->study().unreadable.size(), std::size_t(1));
        QVERIFY(study()->model()->study().unreadable.front().find("stray.calibration.json") !=
                std::string::npos);
        QVERIFY(study()->countLabel()->text().startsWith("5 of 5 recordings"));
        QVERIFY(study()->countLabel()->text().contains("1 result file could not be read"));
        QVERIFY(!study()->tablesNote()->isVisible());  // the command line's tables are current
    }

    // Each row's figures are its result's, as the JSON says them.
    void rowsShowTheirResults() {
        for (const QString& name : {"p01.cwa", "p02.cwa", "p03.cwa", "p04-short.cwa", "p05.cwa"}) {
            const int row = rowOf(name);
            QVERIFY2(row >= 0, qPrintable(name));
            const QAbstractItemModel* m = study()->table()->model();
            const auto cell = [&](int c) { return m->index(row, c).data().toString(); };
            const nlohmann::json j =
                test::readJson(test::outputOf(results_, name, ".calibration.json"));
            QCOMPARE(cell(StudyModel::Status), QString::fromStdString(j["findings"][0]["code"]));
            QCOMPARE(cell(StudyModel::Serial), QString::fromStdString(j["serial"]));
            QCOMPARE(cell(StudyModel::Device), QString("Axivity AX3"));
            QCOMPARE(cell(StudyModel::ErrorBefore),
                     QString::number(j["error_before_mg"].get<double>(), 'f', 2));
            // The refused fit's error after is shown, greyed: its coefficients were not
            // applied; nothing was fitted on the short one.
            QCOMPARE(cell(StudyModel::ErrorAfter),
                     j["error_after_mg"].is_null()
                         ? QString()
                         : QString::number(j["error_after_mg"].get<double>(), 'f', 2));
            const bool greyed = m->index(row, StudyModel::ErrorAfter)
                                    .data(Qt::ForegroundRole)
                                    .value<QBrush>()
                                    .color() == QColor(0x80, 0x80, 0x80);
            QCOMPARE(greyed, j["accepted"] == false);
            if (j["accepted"] == true) {
                QVERIFY(cell(StudyModel::CoefficientsFrom).startsWith("own fit"));
            } else {
                QCOMPARE(cell(StudyModel::CoefficientsFrom),
                         QString(name == "p05.cwa" ? "own fit (robust)" : "none: not fitted"));
                QCOMPARE(cell(StudyModel::Reason),
                         QString(name == "p05.cwa" ? "error_too_high" : "too_short"));
            }
        }
        QCOMPARE(study()->table()->model()->index(rowOf("p05.cwa"), StudyModel::Status).data(),
                 QVariant("refused"));
        QCOMPARE(study()->table()->model()->index(rowOf("p01.cwa"), StudyModel::Status).data(),
                 QVariant("calibrated"));
    }

    // One device's recordings against time: each fitted one's offset and gain per axis at
    // its start, as its result gives them; applied ones filled, a refused fit hollow.
    void plotsADevicesCoefficients() {
        QTableView* t = study()->table();
        t->setCurrentIndex(t->model()->index(rowOf("p03.cwa"), 0));
        QVERIFY(study()->deviceButton()->isEnabled());
        QTest::mouseClick(study()->deviceButton(), Qt::LeftButton);
        DevicePlot* plot = study()->devicePlot();
        QVERIFY(plot && plot->isVisible());
        QCOMPARE(plot->serial(), std::string("1002"));
        QCOMPARE(plot->drawn(), 2);  // p03 applied, p05 a refused fit
        QCOMPARE(plot->leftOut(), 0);
        std::vector<double> filled, hollow;
        for (QAbstractSeries* series : plot->offsetChart()->series())
            if (auto* s = qobject_cast<QScatterSeries*>(series))
                for (const QPointF& p : s->points())
                    (s->brush().style() == Qt::NoBrush ? hollow : filled).push_back(p.y());
        QCOMPARE(filled.size(), std::size_t(3));  // x, y, z of p03
        QCOMPARE(hollow.size(), std::size_t(3));  // and of p05's refused fit
        for (const auto& [name, values] :
             {std::pair{"p03.cwa", &filled}, std::pair{"p05.cwa", &hollow}}) {
            const nlohmann::json j =
                test::readJson(test::outputOf(results_, name, ".calibration.json"));
            for (int a = 0; a < 3; ++a)
                QVERIFY(std::find(values->begin(), values->end(),
                                  j["offset_g"][a].get<double>() * 1000) != values->end());
        }
        // For a person to look at: the table and the device plot as drawn.
        QTest::qWait(100);
        const QDir out(QCoreApplication::applicationDirPath());
        study()->grab().save(out.filePath("study_view.png"));
        plot->grab().save(out.filePath("device_plot.png"));
        // The short recording's device: nothing fitted, nothing drawn, and it says so.
        DevicePlot* none = study()->showDevice("1003");
        QCOMPARE(none->drawn(), 0);
        QCOMPARE(none->leftOut(), 1);
        none->close();
    }

    // The study on one page: its counts, medians and the device that moved most, as the
    // results say them (computed here from their JSON).
    void writesTheStudysOverview() {
        const QString png = path("overview.png");
        QVERIFY(study()->exportOverview(png));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1600, 1200));
        QCOMPARE(image.text("recordings"), QString("5"));
        QCOMPARE(image.text("accepted"), QString("3"));
        QCOMPARE(image.text("refused"), QString("1"));
        QCOMPARE(image.text("not_calibrated"), QString("1"));
        QCOMPARE(image.text("unreadable"), QString("1"));
        QCOMPARE(image.text("devices"), QString("3"));
        std::vector<double> before;
        std::map<std::string, nlohmann::json> byName;
        for (const QString& name : {"p01.cwa", "p02.cwa", "p03.cwa", "p04-short.cwa", "p05.cwa"}) {
            byName[name.toStdString()] =
                test::readJson(test::outputOf(results_, name, ".calibration.json"));
            before.push_back(byName[name.toStdString()]["error_before_mg"].get<double>());
        }
        std::sort(before.begin(), before.end());
        QCOMPARE(image.text("median_error_before_mg"), QString::number(before[2], 'f', 2));
        // Only device 1001 has two accepted recordings (1002's second fit was refused).
        QCOMPARE(image.text("devices_with_repeats"), QString("1"));
        QCOMPARE(image.text("largest_offset_change_serial"), QString("1001"));
        double change = 0;
        for (int a = 0; a < 3; ++a)
            change = std::max(change, std::abs(byName["p02.cwa"]["offset_g"][a].get<double>() -
                                               byName["p01.cwa"]["offset_g"][a].get<double>()) *
                                          1000);
        QCOMPARE(image.text("largest_offset_change_mg"), QString::number(change, 'f', 2));
        image.save(QDir(QCoreApplication::applicationDirPath()).filePath("study_overview.png"));
    }

    void filtersToTheRowsThatNeedALook() {
        StudyWindow* w = study();
        w->showBox()->setCurrentIndex(w->showBox()->findData(int(StudyFilter::Show::NeedsALook)));
        QCOMPARE(w->table()->model()->rowCount(), 2);
        QVERIFY(rowOf("p04-short.cwa") >= 0 && rowOf("p05.cwa") >= 0);
        QVERIFY(w->countLabel()->text().startsWith("2 of 5"));
        w->showBox()->setCurrentIndex(w->showBox()->findData(int(StudyFilter::Show::Accepted)));
        QCOMPARE(w->table()->model()->rowCount(), 3);
        w->showBox()->setCurrentIndex(0);

        // One serial: its two recordings.
        const int serial = w->serialBox()->findText("1001");
        QVERIFY(serial > 0);
        w->serialBox()->setCurrentIndex(serial);
        QCOMPARE(w->table()->model()->rowCount(), 2);
        QVERIFY(rowOf("p01.cwa") >= 0 && rowOf("p02.cwa") >= 0);
        w->serialBox()->setCurrentIndex(0);

        // A name, typed.
        QTest::keyClicks(w->nameBox(), "P03");
        QCOMPARE(w->table()->model()->rowCount(), 1);
        QVERIFY(rowOf("p03.cwa") == 0);
        w->nameBox()->clear();
        QCOMPARE(w->table()->model()->rowCount(), 5);

        // An uncertainty above every accepted one's: none; above zero: the fitted ones.
        double largest = 0;
        for (const StudyEntry& e : w->model()->study().entries)
            if (e.record.accepted) largest = std::max(largest, e.record.calibrationUncertaintyMg);
        QVERIFY(largest > 0);
        double refusedFit = 0;  // the refused fit has an uncertainty too
        for (const StudyEntry& e : w->model()->study().entries)
            if (e.verdict() == "refused") refusedFit = e.record.calibrationUncertaintyMg;
        QVERIFY(refusedFit > 0);
        w->uncertaintyBox()->setValue(std::ceil(std::max(largest, refusedFit) * 10 + 1) / 10);
        QCOMPARE(w->table()->model()->rowCount(), 0);
        w->uncertaintyBox()->setValue(0.1);
        QCOMPARE(w->table()->model()->rowCount(), 4);  // all but the one never fitted
        w->uncertaintyBox()->setValue(0);
        QCOMPARE(w->table()->model()->rowCount(), 5);
    }

    // Sorting compares numbers, not their text ("10.5" after "9.8"), and puts the row
    // without an error after (nothing fitted) at the end.
    void sortsNumbersAsNumbers() {
        QTableView* t = study()->table();
        t->sortByColumn(StudyModel::ErrorAfter, Qt::AscendingOrder);
        const QAbstractItemModel* m = t->model();
        double previous = -1;
        for (int r = 0; r < 4; ++r) {
            const double v = m->index(r, StudyModel::ErrorAfter).data().toString().toDouble();
            QVERIFY(v >= previous);
            previous = v;
        }
        QCOMPARE(m->index(4, StudyModel::Recording).data().toString(), QString("p04-short.cwa"));
        t->sortByColumn(StudyModel::Recording, Qt::AscendingOrder);
        QCOMPARE(m->index(0, StudyModel::Recording).data().toString(), QString("p01.cwa"));
    }

    // The sphere column is drawn: green spans for a covered recording, none for the one
    // without still windows.
    void drawsTheSphereGlyph() {
        QTableView* t = study()->table();
        t->clearSelection();
        QTest::qWait(50);
        const auto greenIn = [&](int row) {
            t->scrollTo(t->model()->index(row, StudyModel::Sphere));
            QTest::qWait(20);
            const QRect cell = t->visualRect(t->model()->index(row, StudyModel::Sphere));
            const QImage shot = t->viewport()->grab(cell).toImage();
            int green = 0;
            for (int y = 0; y < shot.height(); ++y)
                for (int x = 0; x < shot.width(); ++x) {
                    const QColor c = shot.pixelColor(x, y);
                    green += c.green() > 110 && c.red() < 80 && c.blue() < 90;
                }
            return green;
        };
        QVERIFY(greenIn(rowOf("p01.cwa")) > 20);
        QCOMPARE(greenIn(rowOf("p04-short.cwa")), 0);
        QVERIFY(
            !t->model()->index(0, StudyModel::Sphere).data(Qt::ToolTipRole).toString().isEmpty());
    }

    // Enter on a row opens its recording as its result was made: threshold 14 mg, 12 s
    // windows, in the main window's session and its spin boxes.
    void opensARowAsItWasCalibrated() {
        QTableView* t = study()->table();
        const int row = rowOf("p02.cwa");
        t->setCurrentIndex(t->model()->index(row, 0));
        t->setFocus();
        QSignalSpy changed(window_->session(), &Session::recordingChanged);
        QTest::keyClick(t, Qt::Key_Return);
        QVERIFY(changed.wait(30000));
        Session* s = window_->session();
        QCOMPARE(QFileInfo(s->path()).fileName(), QString("p02.cwa"));
        QCOMPARE(s->stillness().sdThresholdG, 0.014);
        QCOMPARE(s->features().windowS, 12.0);
        QCOMPARE(window_->thresholdBox()->value(), 14.0);
        QCOMPARE(window_->windowBox()->value(), 12.0);
        // The same figures as the command line's, from the same options.
        const nlohmann::json j =
            test::readJson(test::outputOf(results_, "p02.cwa", ".calibration.json"));
        QCOMPARE(s->still().windows.size(), j["still_windows"].get<std::size_t>());
    }

    // A person changes the threshold, calibrates and saves into the study with a reason:
    // the result is replaced whole, the earlier one kept in the history, the row shows
    // the review, and a re-run of the command line keeps it. What cannot be saved (not
    // fitted, stale, no reason) changes nothing.
    void savesAChangedResultIntoTheStudy() {
        Session* s = window_->session();
        const QString result = test::outputOf(results_, "p02.cwa", ".calibration.json");
        QCOMPARE(window_->studyResult(),
                 QDir(results_).absoluteFilePath(QFileInfo(result).fileName()));
        const QByteArray before = readAll(result);
        QVERIFY(!window_->saveToStudy("not fitted yet"));
        s->setThresholdMg(16);
        s->calibrate();
        QVERIFY(waitIdle());
        QVERIFY(s->result().has_value());
        QVERIFY(!window_->saveToStudy("   "));
        s->setThresholdMg(16.5);
        QVERIFY(!window_->saveToStudy("stale"));
        QCOMPARE(readAll(result), before);
        QVERIFY(!QDir(QDir(results_).filePath(".accelcal-history")).exists());
        s->setThresholdMg(16);
        s->calibrate();
        QVERIFY(waitIdle());
        const QString reason = "threshold 16 mg: this device's noise floor sits higher";
        QVERIFY(window_->saveToStudy(reason));

        const nlohmann::json j = test::readJson(result);
        QCOMPARE(j["options"]["threshold_mg"].get<double>(), 16.0);
        QCOMPARE(j["options"]["window_s"].get<double>(), 12.0);
        QCOMPARE(j["review"]["reason"].get<std::string>(), reason.toStdString());
        QCOMPARE(j["input"], nlohmann::json::parse(before.toStdString())["input"]);
        const QString earlier = QString::fromStdString(j["review"]["earlier_result"]);
        QVERIFY(earlier.contains("/.accelcal-history/"));
        QCOMPARE(readAll(earlier), before);
        QCOMPARE(study()->table()->model()->index(rowOf("p02.cwa"), StudyModel::Review).data(),
                 QVariant(reason));

        // The study's tables are now behind its results: rebuilt on request, GGIR's CSV
        // then holds the person's coefficients.
        QVERIFY(study()->tablesNote()->isVisible());
        QSignalSpy rebuilt(study(), &StudyWindow::tablesRebuilt);
        QTest::mouseClick(study()->rebuildButton(), Qt::LeftButton);
        QVERIFY(rebuilt.wait(30000));
        QCOMPARE(rebuilt.front().at(0).toBool(), true);
        QVERIFY(!study()->tablesNote()->isVisible());
        const QString ggir =
            QString::fromUtf8(readAll(QDir(results_).filePath("accelcal-ggir-coefficients.csv")));
        // p02's row: the scale the person's result applies (R's 15 digits), not the earlier.
        double rowScaleX = std::nan("");
        for (const QString& line : ggir.split('\n'))
            if (line.startsWith("\"p02.cwa\",")) rowScaleX = line.split(',')[1].toDouble();
        const double newScaleX = j["applied"]["scale"][0].get<double>();
        const double oldScaleX =
            nlohmann::json::parse(before.toStdString())["applied"]["scale"][0].get<double>();
        QVERIFY2(std::abs(rowScaleX - newScaleX) < 1e-13, qPrintable(ggir));
        QVERIFY(std::abs(newScaleX - oldScaleX) > 1e-9);
        const QString summary =
            QString::fromUtf8(readAll(QDir(results_).filePath("accelcal-summary.csv")));
        QVERIFY(summary.contains(QString::number(j["error_after_mg"].get<double>(), 'f', 3)));

        // The command line's re-run with the run's options keeps the person's result.
        const QByteArray saved = readAll(result);
        const test::CliRun rerun = test::cli(
            {"calibrate", "-o", results_, "--threshold", "14", "--window", "12", path("p02.cwa")});
        QCOMPARE(rerun.exitCode, 0);
        QVERIFY2(rerun.out.contains("reviewed by a person, kept"), qPrintable(rerun.out));
        QCOMPARE(readAll(result), saved);
    }

    // A row whose recording has gone (moved since the run): the error names it, and the
    // recording shown stays with its options (p05 was made with 10 s windows, not 12).
    void aRowWhoseRecordingIsGoneChangesNothing() {
        QVERIFY(QFile::rename(path("p05.cwa"), path("p05-moved.cwa")));
        Session* s = window_->session();
        QSignalSpy failed(s, &Session::loadFailed);
        study()->openRow(rowOf("p05.cwa"));
        QVERIFY(failed.wait(30000));
        QVERIFY(failed.front().at(0).toString().endsWith("p05.cwa"));
        QCOMPARE(QFileInfo(s->path()).fileName(), QString("p02.cwa"));
        QCOMPARE(s->featureOptions().windowS, 12.0);
        QCOMPARE(s->features().windowS, 12.0);
        QCOMPARE(s->stillness().sdThresholdG, 0.016);  // as the person left it
        QVERIFY(QFile::rename(path("p05-moved.cwa"), path("p05.cwa")));
    }

    // A device's recordings pooled: p02 opened to be fitted with p01's still windows (its
    // still-point table in the study, made again from p01 when missing), as accelcal-cli
    // calibrate --pool does; a device with no other recording is refused.
    void poolsADevicesRecordings() {
        Session* s = window_->session();
        QSignalSpy changed(s, &Session::recordingChanged);
        // p01's table as the run wrote it, then gone: made again from the recording.
        const QString table = test::outputOf(results_, "p01.cwa", ".still-points.csv");
        const QByteArray written = readAll(table);
        QVERIFY(!written.isEmpty() && QFile::remove(table));
        study()->openPooled(rowOf("p02.cwa"));
        QVERIFY(changed.wait(30000));
        QCOMPARE(readAll(table), written);
        QCOMPARE(QFileInfo(s->path()).fileName(), QString("p02.cwa"));
        QCOMPARE(s->poolTables().size(), std::size_t(1));
        QVERIFY(QString::fromStdString(s->poolTables()[0]).contains("p01.cwa."));
        const std::size_t own = s->still().windows.size();
        s->calibrate();
        QVERIFY(waitIdle());
        QVERIFY(s->result().has_value());
        const auto& codes = s->result()->findings;
        QVERIFY(std::any_of(codes.begin(), codes.end(),
                            [](const Finding& f) { return f.code == finding::kPooled; }));
        QVERIFY(s->result()->stillWindows > own);
        // The command line's pooled fit of the same windows gives the same coefficients.
        const test::CliRun cli = test::cli(
            {"calibrate", "-o", path("pooled-by-cli"), "-q", "--threshold", "16", "--window", "12",
             "--pool", QString::fromStdString(s->poolTables()[0]), path("p02.cwa")});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        const nlohmann::json j =
            test::readJson(test::outputOf(path("pooled-by-cli"), "p02.cwa", ".calibration.json"));
        QCOMPARE(j["still_windows"].get<std::size_t>(), own);  // the recording's own
        for (int a = 0; a < 3; ++a)
            QCOMPARE(j["offset_g"][a].get<double>(), s->result()->coefficients.offsetG[a]);

        QSignalSpy problem(study(), &StudyWindow::problem);
        study()->openPooled(rowOf("p04-short.cwa"));
        QCOMPARE(problem.size(), 1);
        QVERIFY(problem.front().at(1).toString().contains("No other recording of device 1003"));
        QCOMPARE(QFileInfo(s->path()).fileName(), QString("p02.cwa"));
    }

    // Coefficients loaded on one row never follow to the next; loaded and saved into the
    // study, the result names their file, and the row opens with them again.
    void givenCoefficientsTravelWithTheirResult() {
        Session* s = window_->session();
        QSignalSpy changed(s, &Session::recordingChanged);
        study()->openRow(rowOf("p05.cwa"));
        QVERIFY(changed.wait(30000));
        const QString p03 = test::outputOf(results_, "p03.cwa", ".calibration.json");
        QVERIFY(s->loadCoefficients(p03));  // the same device's accepted result
        QVERIFY(s->source() == Session::Source::Given);
        QVERIFY(window_->saveToStudy("p05's own fit was refused: p03's coefficients, same device"));
        const QString p05 = test::outputOf(results_, "p05.cwa", ".calibration.json");
        const nlohmann::json j = test::readJson(p05);
        QCOMPARE(QString::fromStdString(j["options"]["coefficients_file"]), p03);
        QCOMPARE(j["method"].get<std::string>(), std::string("given"));
        // Another row, its own fit: nothing given, and nothing to complain of.
        QSignalSpy failed(s, &Session::loadFailed);
        study()->openRow(rowOf("p01.cwa"));
        QVERIFY(changed.wait(30000));
        QVERIFY(s->source() != Session::Source::Given);
        QCOMPARE(failed.size(), 0);
        // p05 again: with p03's coefficients, as saved.
        study()->openRow(rowOf("p05.cwa"));
        QVERIFY(changed.wait(30000));
        QVERIFY(waitIdle());
        QVERIFY(s->source() == Session::Source::Given);
        QCOMPARE(s->effective().coefficients.offsetG[0], j["offset_g"][0].get<double>());
    }

    // Opened otherwise (File > Open), a recording gets the person's own settings back, not
    // the last study row's.
    void aPlainOpenRestoresThePersonsSettings() {
        Session* s = window_->session();
        QSignalSpy changed(s, &Session::recordingChanged);
        study()->openRow(rowOf("p01.cwa"));  // made with 14 mg and 12 s windows
        QVERIFY(changed.wait(30000));
        QCOMPARE(s->stillness().sdThresholdG, 0.014);
        QCOMPARE(s->features().windowS, 12.0);
        window_->open(path("p03.cwa"));
        QVERIFY(changed.wait(30000));
        QCOMPARE(s->stillness().sdThresholdG, 0.013);  // the default, as before the study
        QCOMPARE(s->features().windowS, 10.0);
        QCOMPARE(window_->windowBox()->value(), 10.0);
        QVERIFY(s->poolTables().empty());
        QVERIFY(window_->studyResult().isEmpty());
    }

    // A folder that is not there: the error names it, and the table shown stays.
    void aMissingFolderIsReported() {
        QSignalSpy loaded(study(), &StudyWindow::loaded);
        study()->openFolder(path("nowhere"));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.front().at(0).toBool(), false);
        QVERIFY(loaded.front().at(1).toString().contains("nowhere"));
        QCOMPARE(study()->model()->rowCount(), 5);
    }

    void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    StudyViewTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_study_view.moc"
