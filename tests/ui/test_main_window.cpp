// SPDX-License-Identifier: GPL-3.0-or-later
// The main window driven like a user would: open a simulated recording, drag the
// threshold line, zoom and pan, fail to open a bad file, cancel a load, change the
// window length; the counters and the shading are checked against the core.
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QWheelEvent>

#include <atomic>
#include <chrono>
#include <thread>

#include "accelcal/error.h"
#include "accelcal/exclusions.h"
#include "accelcal/gates.h"
#include "accelcal/simulate.h"
#include "background_task.h"
#include "coverage_panel.h"
#include "csv_import_dialog.h"
#include "device_writers.h"
#include "main_window.h"
#include "metadata_panel.h"
#include "overlay_bands.h"
#include "results_panel.h"
#include "sd_histogram.h"
#include "sd_plot.h"
#include "session.h"
#include "still_shading.h"
#include "test_support.h"
#include "time_plot.h"
#include "view_range.h"
#include "vtk_view.h"
#include "wait_idle.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

void wheel(QWidget* w, QPoint at, int clicks) {
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120 * clicks), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

// The still windows the core selects at this threshold.
std::size_t coreStillCount(const Session& s, double thresholdMg) {
    StillnessOptions o = s.stillness();
    o.sdThresholdG = thresholdMg / 1000;
    return selectStill(s.features(), o).windows.size();
}

}  // namespace

class MainWindowTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString recording_, other_;
    std::unique_ptr<MainWindow> window_;

    bool waitIdle(int ms = 30000) { return test::waitUntilIdle(*window_->session(), ms, 50); }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("accelcal-tests");
        QSettings().clear();
        useRecordingClock();
        SimulationOptions o;
        o.days = 1;
        o.rateHz = 25;
        o.seed = 3;
        SimulatedRecording a(o);
        recording_ = dir_.filePath("day.cwa");
        test::writeCwa(a, recording_.toStdString());
        o.days = 3;  // large enough that a cancel lands while it is read
        o.rateHz = 50;
        o.seed = 4;
        SimulatedRecording b(o);
        other_ = dir_.filePath("morning.cwa");
        test::writeCwa(b, other_.toStdString());
        window_ = std::make_unique<MainWindow>();
        window_->resize(1400, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }

    void opensARecording() {
        window_->open(recording_);
        QVERIFY(window_->progressBar()->isVisible() || window_->session()->hasRecording());
        QVERIFY(waitIdle());
        Session* s = window_->session();
        QVERIFY(s->hasRecording());
        QCOMPARE(s->recording()->store.size(), std::size_t(86400 * 25));
        QCOMPARE(window_->metadata()->value("Format"), QString("cwa"));
        QCOMPARE(window_->metadata()->value("Device"), QString("Axivity AX3"));
        QVERIFY(window_->metadata()->value("Rate").startsWith("25 Hz nominal"));
        QCOMPARE(window_->metadata()->value("Temperature"), QString("yes"));
        QVERIFY(!window_->progressBar()->isVisible());
        // The whole day is shown, and the series hold about two points per pixel column.
        QVERIFY(std::abs(window_->viewRange()->spanS() - 86400) < 1e-6);
        const int points = window_->timePlot()->series(kX)->count();
        QVERIFY2(points > 500 && points <= 2 * 1400, qPrintable(QString::number(points)));
        QCOMPARE(window_->coverage()->stillText(), QString("%1 of %2 complete windows")
                                                       .arg(coreStillCount(*s, 13))
                                                       .arg(s->still().completeWindows));
        QVERIFY(window_->coverage()->covered());
        // The two time plots line up (to the pixel: margins are whole pixels).
        QTRY_VERIFY(std::abs(window_->timePlot()->plotArea().left() -
                             window_->sdPlot()->plotArea().left()) < 1);
        QTRY_VERIFY(std::abs(window_->timePlot()->plotArea().right() -
                             window_->sdPlot()->plotArea().right()) < 1);
    }

    void draggingTheThresholdLineUpdatesCountersAndShading() {
        Session* s = window_->session();
        SdPlot* plot = window_->sdPlot();
        const std::size_t before = s->still().windows.size();
        const std::size_t bandsBefore = window_->timePlot()->shading()->bands().size();
        const int x = static_cast<int>(plot->plotArea().center().x());
        const int y = static_cast<int>(plot->thresholdY());
        QTest::mousePress(plot->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(x, y));
        QTest::mouseMove(plot->viewport(), QPoint(x, y - 20));
        QTest::mouseMove(plot->viewport(), QPoint(x, y - 60));  // up: a higher threshold
        QTest::mouseRelease(plot->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(x, y - 60));
        const double mg = s->stillness().sdThresholdG * 1000;
        QVERIFY2(mg > 20, qPrintable(QString::number(mg)));
        QCOMPARE(window_->thresholdBox()->value(), mg);  // the spin box follows the line
        QCOMPARE(s->still().windows.size(), coreStillCount(*s, mg));
        QVERIFY(s->still().windows.size() > before);
        QCOMPARE(window_->coverage()->stillText(), QString("%1 of %2 complete windows")
                                                       .arg(coreStillCount(*s, mg))
                                                       .arg(s->still().completeWindows));
        QVERIFY(!window_->timePlot()->shading()->bands().empty());
        // Down to 3 mg, below the noise floor: few still windows, the sphere no longer covered.
        window_->thresholdBox()->setValue(3.0);
        QCOMPARE(s->stillness().sdThresholdG, 0.003);
        QCOMPARE(s->still().windows.size(), coreStillCount(*s, 3));
        QVERIFY(window_->timePlot()->shading()->bands().size() < bandsBefore);
        qInfo("threshold line at %d px for 13 mg, %.1f px for 3 mg", y, plot->thresholdY());
        QVERIFY(std::abs(plot->thresholdY() - y) > 15);  // the line moved with the spin box
        window_->thresholdBox()->setValue(13.0);
    }

    void histogramThresholdLineDrags() {
        SdHistogram* h = window_->histogram();
        const int x = static_cast<int>(h->thresholdX());
        const int y = static_cast<int>(h->chart()->plotArea().center().y());
        QTest::mousePress(h->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(x, y));
        QTest::mouseMove(h->viewport(), QPoint(x + 40, y));
        QTest::mouseRelease(h->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(x + 40, y));
        const double mg = window_->session()->stillness().sdThresholdG * 1000;
        QVERIFY2(mg > 14, qPrintable(QString::number(mg)));  // right: a higher threshold
        QCOMPARE(window_->thresholdBox()->value(), mg);
        QVERIFY(std::abs(h->thresholdX() - (x + 40)) < 2);
        window_->thresholdBox()->setValue(13.0);
    }

    void histogramShowsTheNoiseFloor() {
        const std::vector<int>& counts = window_->histogram()->counts();
        const auto peak = std::max_element(counts.begin(), counts.end()) - counts.begin();
        const double peakMg = SdHistogram::binEdgeMg(static_cast<int>(peak));
        qInfo("histogram peak at %.1f mg (simulated noise 4 mg)", peakMg);
        QVERIFY(peakMg > 2.5 && peakMg < 6);
    }

    void zoomAndPanChangeTheAxes() {
        ViewRange* r = window_->viewRange();
        TimePlot* plot = window_->timePlot();
        const double span = r->spanS();
        const QPoint centre = plot->plotArea().center().toPoint();
        wheel(plot->viewport(), centre, 3);  // zoom in around the cursor
        QVERIFY(r->spanS() < 0.6 * span);
        const QDateTime axisMin = plot->timeAxis()->min();
        QCOMPARE(axisMin.toMSecsSinceEpoch(), qint64(std::floor(r->startS() * 1000)));
        // The SD plot follows.
        QCOMPARE(window_->sdPlot()->timeAxis()->min(), axisMin);
        const double start = r->startS();
        QTest::mousePress(plot->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
        QTest::mouseMove(plot->viewport(), centre + QPoint(200, 0));
        QTest::mouseRelease(plot->viewport(), Qt::LeftButton, Qt::NoModifier,
                            centre + QPoint(200, 0));
        QVERIFY(r->startS() < start);  // dragged right: earlier times
        // Rubber band (Shift+drag) to a few seconds: the samples themselves.
        const double t0 = r->startS();
        QTest::mousePress(plot->viewport(), Qt::LeftButton, Qt::ShiftModifier, centre);
        QTest::mouseMove(plot->viewport(), centre + QPoint(5, 0));
        QTest::mouseRelease(plot->viewport(), Qt::LeftButton, Qt::ShiftModifier,
                            centre + QPoint(5, 0));
        QVERIFY(r->spanS() < span / 50);
        QVERIFY(r->startS() > t0);
        for (int i = 0; i < 12; ++i)
            wheel(plot->viewport(), centre, 3);
        QVERIFY(r->spanS() < 10);
        QVERIFY(window_->timePlot()->series(kY)->count() < 400);  // single samples
        // The tracker names the time and the values under the mouse.
        QTest::mouseMove(plot->viewport(), centre);
        QVERIFY2(window_->timePlot()->trackerText().contains(" g"),
                 qPrintable(window_->timePlot()->trackerText()));
        // Double-click: the whole recording again.
        QTest::mouseDClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
        QCOMPARE(r->spanS(), r->fullEndS() - r->fullStartS());
    }

    // Ctrl+drag on the time plot excludes a stretch (not worn, on a shaker): its windows
    // stop being still; Ctrl+click takes it back; the list saved is what the command
    // line reads with --exclude, and gives the same still windows.
    void stretchesAreExcludedByHand() {
        Session* s = window_->session();
        window_->viewRange()->reset();
        TimePlot* plot = window_->timePlot();
        const QRectF a = plot->plotArea();
        const std::size_t before = s->still().windows.size();
        const int y = static_cast<int>(a.center().y());
        const QPoint from(static_cast<int>(a.left() + 0.1 * a.width()), y),
            to(static_cast<int>(a.left() + 0.4 * a.width()), y);
        QTest::mousePress(plot->viewport(), Qt::LeftButton, Qt::ControlModifier, from);
        QTest::mouseMove(plot->viewport(), (from + to) / 2);
        QTest::mouseMove(plot->viewport(), to);
        QTest::mouseRelease(plot->viewport(), Qt::LeftButton, Qt::ControlModifier, to);
        QCOMPARE(s->exclusions().size(), std::size_t(1));
        const Exclusion e = s->exclusions().front();
        QVERIFY(std::fabs(e.startS - plot->timeAt(from.x())) < 1 &&
                std::fabs(e.endS - plot->timeAt(to.x())) < 1);
        QVERIFY(s->still().windows.size() < before);
        QVERIFY(s->still().excludedWindows > 0);
        for (std::uint32_t i : s->still().windows) {
            const Window& w = s->features().windows[i];
            QVERIFY(w.startS + s->features().windowS <= e.startS || w.startS >= e.endS);
        }
        QVERIFY(window_->coverage()->stillText().contains("excluded by hand"));
        QCOMPARE(plot->exclusionBands()->bands().size(), std::size_t(1));
        QCOMPARE(window_->sdPlot()->exclusionBands()->bands().size(), std::size_t(1));
        // Saved, read as the command line reads it: the same windows.
        const QString list = dir_.filePath("day.exclusions.csv");
        QVERIFY(window_->saveExclusions(list));
        StillnessOptions cli = s->stillness();
        cli.exclusions = readExclusions(list.toStdString());
        QCOMPARE(cli.exclusions.size(), std::size_t(1));
        QVERIFY(std::fabs(cli.exclusions.front().startS - e.startS) < 1e-3);
        QCOMPARE(selectStill(s->features(), cli).windows, s->still().windows);
        // Ctrl+click inside it: taken back.
        const QPoint inside = (from + to) / 2;
        QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::ControlModifier, inside);
        QVERIFY(s->exclusions().empty());
        QCOMPARE(s->still().windows.size(), before);
        // And loaded again from the file.
        QVERIFY(window_->loadExclusions(list));
        QCOMPARE(s->exclusions().size(), std::size_t(1));
        s->setExclusions({});
    }

    // A CSV the automatic reading cannot read (no time column here): the error offers to
    // choose how to read it; the choices read it, say the same as command-line options,
    // and are remembered for files named alike (P01.csv, P02.csv).
    void aCsvCanBeReadWithChosenOptions() {
        std::string rows;
        for (int i = 0; i < 25 * 600; ++i)
            rows += i % 2 ? "0.012,-0.020,0.998\n" : "0.010,-0.022,1.001\n";
        const QString first = dir_.filePath("P01.csv"), second = dir_.filePath("P02.csv");
        test::writeText(first.toStdString(), rows);
        test::writeText(second.toStdString(), rows);
        window_->open(first);
        QVERIFY(waitIdle());
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        bool offered = false;
        for (QAbstractButton* b : window_->errorBox()->buttons())
            offered = offered || b->text().startsWith("Choose how to read it");
        QVERIFY2(offered, qPrintable(window_->errorBox()->text()));
        const QString problem = window_->errorBox()->text();
        window_->errorBox()->close();
        CsvImportDialog dialog(first, {}, problem);
        QCOMPARE(dialog.preview()->columnCount(), 3);
        QCOMPARE(dialog.preview()->item(0, 2)->text(), QString("1.001"));
        dialog.columnBox(0)->setCurrentIndex(dialog.columnBox(0)->findData(-2));  // time: none
        dialog.rateBox()->setValue(25);
        QCOMPARE(dialog.commandLine(), QString("--columns time=none --rate 25"));
        const ReadOptions chosen = dialog.options();
        QVERIFY(chosen.columns.noTime && chosen.rateHz == 25);
        CsvImportDialog::remember(first, chosen);
        QCOMPARE(CsvImportDialog::patternOf(second), QString("P##.csv"));
        // The second file of the pattern opens with them, without asking.
        window_->open(second);
        QVERIFY(waitIdle());
        QCOMPARE(window_->session()->path(), second);
        QCOMPARE(window_->session()->recording()->info.nominalRateHz, 25.0);
        QCOMPARE(window_->session()->recording()->store.size(), std::size_t(25 * 600));
        QVERIFY(window_->session()->readOptions().columns.noTime);
        window_->open(recording_);
        QVERIFY(waitIdle());
    }

    void aBadFileShowsAnErrorAndKeepsTheRecording() {
        const QString bad = dir_.filePath("broken.csv");
        test::writeText(bad.toStdString(), "this is not,a recording\nat,all\n");
        const auto before = window_->session()->recording();
        window_->open(bad);
        QVERIFY(waitIdle());
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        QVERIFY2(window_->errorBox()->text().contains("broken.csv"),
                 qPrintable(window_->errorBox()->text()));
        QCOMPARE(window_->session()->recording(), before);
        QCOMPARE(window_->session()->path(), recording_);
        window_->errorBox()->close();
    }

    // A recording larger than the memory it may take is refused with a message that
    // says how much it needs and what to do, before it is read (the .cwa's size tells);
    // the window and the recording it shows stay.
    void aRecordingTooLargeForMemoryIsRefused() {
        const auto before = window_->session()->recording();
        const std::uint64_t needs =
            bytesToHold(3 * 86400 * 50, true);  // morning.cwa: 3 days at 50 Hz
        window_->session()->setMemoryBudget(needs / 4);
        QElapsedTimer t;
        t.start();
        window_->open(other_);
        QVERIFY(waitIdle());
        qInfo("refused in %lld ms", static_cast<long long>(t.elapsed()));
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        const QString text = window_->errorBox()->text();
        QVERIFY2(text.contains("morning.cwa") && text.contains("too large to show") &&
                     text.contains("13 million samples") && text.contains("accelcal-cli"),
                 qPrintable(text));
        QCOMPARE(window_->session()->recording(), before);
        window_->errorBox()->close();
        window_->session()->setMemoryBudget(0);
    }

    void loadingCanBeCancelled() {
        const auto before = window_->session()->recording();
        window_->open(other_);
        QVERIFY(window_->cancelButton()->isVisible());
        QTest::mouseClick(window_->cancelButton(), Qt::LeftButton);
        QVERIFY(waitIdle());
        QCOMPARE(window_->session()->recording(), before);
        QVERIFY(!window_->cancelButton()->isVisible());
        QVERIFY(!window_->errorBox() || !window_->errorBox()->isVisible());
        // And it opens when not cancelled.
        window_->open(other_);
        QVERIFY(waitIdle());
        QCOMPARE(window_->session()->path(), other_);
        window_->open(recording_);
        QVERIFY(waitIdle());
    }

    // Reading takes seconds for a long recording: the time plot draws what has been read
    // as it comes, over the span the file's size gives. Meanwhile the overlays of the
    // recording open before are hidden and the mouse does not zoom; then the recording
    // itself. A read cancelled half way leaves the plot as it was.
    void theTraceIsDrawnWhileTheFileIsRead() {
        Session* s = window_->session();
        TimePlot* plot = window_->timePlot();
        QCOMPARE(s->path(), recording_);
        const double spanBefore = window_->viewRange()->spanS();
        int previews = 0, drawnAsRead = 0;
        LoadPreview::Snapshot last;
        auto connection = connect(s, &Session::previewed, this, [&] {
            const auto preview = s->loadPreview();
            if (!preview) return;
            ++previews;
            last = preview->snapshot();
            // The plot redrew before this slot (it connected first), from a snapshot at
            // most a few buckets shorter than this one.
            const QLineSeries* x = plot->series(kX);
            bool same = x->count() > 0 && x->count() <= 2 * static_cast<int>(last.timeS.size());
            for (int k = 0; same && k < x->count(); ++k) {
                const std::size_t b = static_cast<std::size_t>(k / 2);
                same = x->at(k) ==
                       QPointF(last.timeS[b] * 1000, k % 2 ? last.hi[kX][b] : last.lo[kX][b]);
            }
            drawnAsRead += same;
            const double axisStartS = plot->timeAxis()->min().toMSecsSinceEpoch() / 1000.0,
                         axisEndS = plot->timeAxis()->max().toMSecsSinceEpoch() / 1000.0;
            QVERIFY(std::abs(axisStartS - last.firstS) < 0.001);
            QVERIFY2(std::abs(axisEndS - last.expectedEndS) < 0.01 * 3 * 86400,
                     qPrintable(QString::number(axisEndS - last.expectedEndS)));
            QVERIFY(!plot->shading()->isVisible());
            QVERIFY(!plot->gapBands()->isVisible());
            // Nothing of the recording before reads as this one's: its SDs are not drawn,
            // and the panels that describe it are greyed.
            QCOMPARE(window_->sdPlot()->series()->count(), 0);
            QVERIFY(window_->histogram()->counts().empty());
            const QWidget* panels[] = {window_->sdPlot(), window_->histogram(), window_->results(),
                                       window_->coverage(), window_->metadata()};
            for (const QWidget* w : panels)
                QVERIFY2(!w->isEnabled(), w->metaObject()->className());
            wheel(plot->viewport(), plot->plotArea().center().toPoint(), 2);
            QCOMPARE(window_->viewRange()->spanS(), spanBefore);
        });
        window_->open(other_);
        QVERIFY(waitIdle());
        disconnect(connection);
        qInfo("%d previews", previews);
        QVERIFY(previews >= 1);
        QCOMPARE(drawnAsRead, previews);
        // The last came when all was read: every sample is in one of its buckets.
        const auto r = s->recording();
        QCOMPARE(s->path(), other_);
        QCOMPARE(last.timeS.size(),
                 (r->store.size() + last.bucketSamples - 1) / last.bucketSamples);
        QCOMPARE(last.expectedEndS, r->store.time().at(r->store.size() - 1));
        // Now the recording: its overview over the view's range, the overlays back.
        QVERIFY(!s->loadPreview());
        QVERIFY(plot->shading()->isVisible() && plot->gapBands()->isVisible());
        QVERIFY(window_->sdPlot()->series()->count() > 0 && window_->results()->isEnabled());
        QVERIFY(!window_->histogram()->counts().empty() && window_->sdPlot()->isEnabled());
        QVERIFY(std::abs(window_->viewRange()->spanS() - 3 * 86400) < 20);
        QCOMPARE(plot->timeAxis()->min().toMSecsSinceEpoch(),
                 qint64(std::floor(window_->viewRange()->startS() * 1000)));
        QCOMPARE(plot->series(kX)->points().first().x(), r->store.time().at(0) * 1000);

        // Cancelled once the first part is drawn: the plot is the one before again.
        window_->open(recording_);
        QVERIFY(waitIdle());
        const QList<QPointF> before = plot->series(kX)->points();
        const QList<QPointF> sdBefore = window_->sdPlot()->series()->points();
        bool cancelled = false;
        connection = connect(s, &Session::previewed, this, [&] {
            if (s->loadPreview() && !cancelled) {
                QVERIFY(plot->series(kX)->points() != before);
                s->cancel();
                cancelled = true;
            }
        });
        window_->open(other_);
        QVERIFY(waitIdle());
        disconnect(connection);
        QVERIFY(cancelled);
        QCOMPARE(s->path(), recording_);
        QCOMPARE(plot->series(kX)->points(), before);
        QVERIFY(plot->shading()->isVisible());
        QCOMPARE(window_->sdPlot()->series()->points(), sdBefore);  // its SDs back
        QVERIFY(window_->results()->isEnabled() && window_->sdPlot()->isEnabled());
        QCOMPARE(plot->timeAxis()->min().toMSecsSinceEpoch(),
                 qint64(std::floor(window_->viewRange()->startS() * 1000)));
    }

    // What a Session's destructor relies on: stop() cancels the work and returns only
    // once the work has returned, so nothing runs on into the members destroyed next.
    void stoppingATaskWaitsForItsWork() {
        BackgroundTask task;
        std::atomic<bool> returned{false};
        QVERIFY(task.start([&returned](const Progress& progress) -> std::any {
            struct Mark {
                std::atomic<bool>& flag;
                ~Mark() { flag = true; }
            } mark{returned};
            for (;;) {
                progress.checkCancel();
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            }
        }));
        QTest::qWait(20);
        QVERIFY(task.running());
        task.stop();
        QVERIFY(returned);
        QVERIFY(!task.running());
    }

    // A session closed while it reads (the window closed during a load), at once and in
    // the middle of the read: its destructor stops the work first (a smoke test of the
    // path, run under the sanitizers too; the race it closes is too narrow to provoke).
    void aSessionClosedWhileReadingStopsItsWork() {
        for (int round = 0; round < 3; ++round) {
            auto session = std::make_unique<Session>();
            session->open(other_);
            QVERIFY(session->busy());
            QTest::qWait(round * 20);  // closed at once, and in the middle of the read
            session.reset();
        }
        QTest::qWait(100);  // a late queued signal would reach a dead session now
    }

    void windowLengthIsRecomputedInTheBackground() {
        Session* s = window_->session();
        const std::size_t windows = s->features().windows.size();
        window_->windowBox()->setValue(5);
        QVERIFY(s->busy());  // the GUI thread did not compute it
        QVERIFY(waitIdle());
        QCOMPARE(s->features().windowS, 5.0);
        QCOMPARE(s->features().windows.size(), 2 * windows);
        qInfo("threshold %.1f mg", s->stillness().sdThresholdG * 1000);
        QCOMPARE(s->still().windows.size(), coreStillCount(*s, 13));
        window_->windowBox()->setValue(10);
        QVERIFY(waitIdle());
        QCOMPARE(s->features().windows.size(), windows);
    }

    void screenshotIsNotBlank() {
        QTest::qWait(100);
        const QImage shot = window_->grab().toImage();
        QVERIFY(shot.width() >= 1000 && shot.height() >= 600);
        // Count pixels far from the background: the plots, labels and panels.
        const QRgb background = shot.pixel(2, shot.height() / 2);
        int differing = 0;
        QSet<QRgb> colours;
        for (int y = 0; y < shot.height(); y += 3)
            for (int x = 0; x < shot.width(); x += 3) {
                const QRgb p = shot.pixel(x, y);
                colours.insert(p);
                if (qAbs(qRed(p) - qRed(background)) + qAbs(qGreen(p) - qGreen(background)) +
                        qAbs(qBlue(p) - qBlue(background)) >
                    60)
                    ++differing;
            }
        const double fraction = double(differing) / ((shot.width() / 3) * (shot.height() / 3));
        qInfo("screenshot %dx%d: %.0f%% of pixels differ from the background, %lld colours",
              shot.width(), shot.height(), fraction * 100, static_cast<long long>(colours.size()));
        QVERIFY(fraction > 0.03);
        QVERIFY(colours.size() > 50);
        shot.save(QDir(QCoreApplication::applicationDirPath()).filePath("main_window.png"));
    }

    void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_main_window.moc"
