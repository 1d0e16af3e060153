// SPDX-License-Identifier: GPL-3.0-or-later
// Calibrating from the GUI: the fit runs in the background and gives the core's
// numbers, can be cancelled, goes stale when settings change; the sphere view renders
// the points and the sphere; a window picked on the sphere shows in the time plots and
// back; coefficients are saved and loaded.
#include <QtTest>

#include <sys/resource.h>

#include <csignal>
#include <fstream>

#include <nlohmann/json.hpp>

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableWidget>

#include "accelcal/coefficient_files.h"
#include "accelcal/corrected_export.h"
#include "accelcal/datetime.h"
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "main_window.h"
#include "residual_plot.h"
#include "results_panel.h"
#include "session.h"
#include "sphere_view.h"
#include "test_support.h"
#include "time_plot.h"
#include "view_range.h"
#include "vtk_view.h"
#include "wait_idle.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

// Pixels of roughly this colour in the image.
int countColour(const QImage& image, QColor colour, int tolerance = 60) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor p = image.pixelColor(x, y);
            if (std::abs(p.red() - colour.red()) + std::abs(p.green() - colour.green()) +
                    std::abs(p.blue() - colour.blue()) <
                tolerance)
                ++n;
        }
    return n;
}

}  // namespace

class CalibrationGuiTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    SimulationOptions simulation_;
    std::unique_ptr<MainWindow> window_;

    Session* session() { return window_->session(); }
    bool waitIdle(int ms = 60000) { return test::waitUntilIdle(*session(), ms, 50); }

    // Brings the tab of w's dock to the front, as a click on the tab does.
    static void showDockOf(QWidget* w) {
        auto* dock = qobject_cast<QDockWidget*>(w->parentWidget());
        QVERIFY(dock);
        dock->raise();
        QCoreApplication::processEvents();
    }

private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("accelcal-tests");
        QSettings().clear();
        useRecordingClock();
        simulation_.days = 2;
        simulation_.rateHz = 25;
        simulation_.seed = 8;
        SimulatedRecording source(simulation_);
        const QString path = dir_.filePath("two-days.cwa");
        test::writeCwa(source, path.toStdString());
        window_ = std::make_unique<MainWindow>();
        window_->resize(1600, 1000);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));  // for the keyboard shortcuts
        window_->open(path);
        QVERIFY(waitIdle());
        QVERIFY(session()->hasRecording());
    }

    void fitInTheBackgroundGivesTheCoresNumbers() {
        QVERIFY(!session()->result());
        QTest::keyClick(window_.get(), Qt::Key_F5);  // the shortcut
        QVERIFY(session()->busy());
        QVERIFY(waitIdle());
        QVERIFY(session()->result().has_value());
        const CalibrationResult core =
            calibrate(session()->stillPoints(), session()->calibrationOptions());
        const CalibrationResult& gui = *session()->result();
        QCOMPARE(gui.method, FitMethod::Robust);
        QCOMPARE(gui.stillWindows, core.stillWindows);
        QCOMPARE(gui.iterations, core.iterations);
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(gui.coefficients.offsetG[a], core.coefficients.offsetG[a]);
            QCOMPARE(gui.coefficients.scale[a], core.coefficients.scale[a]);
            QCOMPARE(gui.coefficients.temperatureCoefficientGPerC[a],
                     core.coefficients.temperatureCoefficientGPerC[a]);
        }
        QCOMPARE(gui.errorAfterMg, core.errorAfterMg);
        QVERIFY(gui.accepted);
        QVERIFY(test::calibrationFunctionDistanceG(gui.coefficients, simulation_.truth) < 0.001);
        // The panel shows it: the table, the errors, the verdict in green.
        ResultsPanel* p = window_->results();
        QVERIFY(p->coefficients()->item(1, 0)->text().startsWith(
            QString::number(gui.coefficients.scale[0], 'f', 5)));
        QVERIFY(p->coefficients()->item(1, 0)->text().contains(
            "±"));  // standard errors (jackknife over orientations)
        QVERIFY(p->summary().contains(QString::number(gui.errorAfterMg, 'f', 2) + " mg after"));
        QVERIFY(p->verdict().contains("<b>Accepted:") && p->verdict().contains("#1a7f37"));
        for (int a = 0; a < 3; ++a)
            QCOMPARE(session()->applied().scale[a], gui.coefficients.scale[a]);
    }

    // The screenshot the AppStream metadata shows (packaging/screenshots/): the window on
    // a laptop's 1366 x 768 screen after a fit. Written to the build folder each run;
    // ACCELCAL_UPDATE_BASELINES=1 puts it in the source tree for the next release.
    void takesTheScreenshotOfThePackage() {
        window_->resize(1366, 768);
        QTest::qWait(800);  // the plots and the sphere repaint at the new size
        const QImage shot = window_->grab().toImage();
        QVERIFY(!shot.isNull());
        QVERIFY(countColour(shot, QColor(255, 255, 255), 30) <
                shot.width() * shot.height());  // not blank
        const QString built = QStringLiteral(ACCELCAL_SCREENSHOT_DIR "/main-window.png");
        QVERIFY(QDir().mkpath(QFileInfo(built).path()));
        QVERIFY(shot.save(built));
        const QString kept =
            QStringLiteral(ACCELCAL_SOURCE_DIR "/packaging/screenshots/main-window.png");
        if (qEnvironmentVariableIsSet("ACCELCAL_UPDATE_BASELINES")) QVERIFY(shot.save(kept));
        QVERIFY2(QFile::exists(kept),
                 qPrintable("no " + kept + " (ACCELCAL_UPDATE_BASELINES=1 writes it)"));
        window_->resize(1600, 1000);
        QTest::qWait(200);
    }

    void settingsMakeTheResultStale() {
        QVERIFY(!session()->resultStale());
        window_->thresholdBox()->setValue(14);
        QVERIFY(session()->resultStale());
        window_->thresholdBox()->setValue(13);
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
        window_->methodBox()->setCurrentText("converged");
        QVERIFY(session()->resultStale());
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        QCOMPARE(session()->result()->method, FitMethod::Converged);
        window_->methodBox()->setCurrentText("robust");
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        // Every setting that changes the still windows: the guard, and the window length
        // (its windows are computed again in the background).
        QVERIFY(!session()->resultStale());
        const double guardG = window_->guardBox()->value();
        window_->guardBox()->setValue(guardG * 0.9);
        QVERIFY(session()->resultStale());
        window_->guardBox()->setValue(guardG);
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
        const double windowS = window_->windowBox()->value();
        window_->windowBox()->setValue(windowS * 2);
        QVERIFY(waitIdle());
        QCOMPARE(session()->features().windowS, windowS * 2);
        QVERIFY(session()->resultStale());
        window_->windowBox()->setValue(windowS);
        QVERIFY(waitIdle());
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
    }

    void theEventLoopRunsDuringALongFit() {
        // Converged on all windows with the gates open: many iterations over many points.
        int ticks = 0;
        QTimer timer;
        timer.setTimerType(Qt::PreciseTimer);
        connect(&timer, &QTimer::timeout, [&] { ++ticks; });
        timer.start(5);
        window_->thresholdBox()->setValue(1000);
        window_->methodBox()->setCurrentText("converged");
        QTest::qWait(300);  // let the plots and the sphere repaint first
        QElapsedTimer t;
        t.start();
        session()->compareMethods();
        int ticksWhileBusy = 0;
        const int ticksAtStart = ticks;
        while (session()->busy()) {
            QTest::qWait(1);
            ticksWhileBusy = ticks - ticksAtStart;
        }
        qInfo("comparison of three fits on %zu windows: %lld ms, %d timer ticks meanwhile",
              session()->still().windows.size(), static_cast<long long>(t.elapsed()),
              ticksWhileBusy);
        QVERIFY(ticksWhileBusy > 3);
        QCOMPARE(session()->comparison().size(), std::size_t(3));
        QVERIFY(window_->results()->comparison()->isVisible());
        QTableWidget* table = window_->results()->comparison();
        QCOMPARE(table->rowCount(), 14);
        for (int col = 0; col < 3; ++col)
            QVERIFY(table->item(13, col) && !table->item(13, col)->text().isEmpty());
        window_->thresholdBox()->setValue(13);
        window_->methodBox()->setCurrentText("robust");
    }

    // Each cancel starts from results made with other settings than the cancelled work's,
    // so a cancel ignored (the work finishing, or its results applied) shows.
    void aComparisonCanBeCancelled() {
        QCOMPARE(window_->thresholdBox()->value(), 13.0);
        session()->compareMethods();
        QVERIFY(waitIdle());
        const auto before = session()->comparison();
        QCOMPARE(before.size(), std::size_t(3));
        window_->thresholdBox()->setValue(1000);
        QVERIFY(before[0].stillWindows < session()->still().windows.size());
        QSignalSpy cancelled(session(), &Session::taskCancelled);
        session()->compareMethods();
        session()->cancel();
        QVERIFY(waitIdle());
        QCOMPARE(cancelled.size(), 1);  // it stopped on cancel, not by finishing
        QCOMPARE(session()->comparison().size(), before.size());
        for (std::size_t i = 0; i < before.size(); ++i) {
            QCOMPARE(session()->comparison()[i].stillWindows, before[i].stillWindows);
            QCOMPARE(session()->comparison()[i].errorAfterMg, before[i].errorAfterMg);
        }
        window_->thresholdBox()->setValue(13);
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
    }

    void aCancelledFitLeavesTheResultItHad() {
        QVERIFY(!session()->resultStale());
        const CalibrationResult before = *session()->result();
        const Coefficients appliedBefore = session()->applied();
        window_->thresholdBox()->setValue(1000);
        window_->methodBox()->setCurrentText("converged");  // many iterations: time to cancel
        QVERIFY(before.stillWindows < session()->still().windows.size());
        QSignalSpy cancelled(session(), &Session::taskCancelled);
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(session()->busy());
        session()->cancel();
        QVERIFY(waitIdle());
        QCOMPARE(cancelled.size(), 1);
        QCOMPARE(session()->result()->stillWindows, before.stillWindows);
        QCOMPARE(session()->result()->method, before.method);
        QCOMPARE(session()->applied().offsetG, appliedBefore.offsetG);
        QVERIFY(session()->resultStale());  // still the result of other settings
        window_->thresholdBox()->setValue(13);
        window_->methodBox()->setCurrentText("robust");
        QTest::keyClick(window_.get(), Qt::Key_F5);
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
    }

    void theSphereViewRendersPointsAndSphere() {
        SphereView* sphere = window_->sphere();
        QTRY_COMPARE(sphere->pointCount(0), static_cast<int>(session()->still().windows.size()));
        QCOMPARE(sphere->pointCount(1), sphere->pointCount(0));
        const QImage all = sphere->view()->frame();
        all.save(QDir(QCoreApplication::applicationDirPath()).filePath("sphere_view.png"));
        QVERIFY(all.width() > 300 && all.height() > 250);
        // Each layer alone: the corrected points lie close to the raw ones and hide many of them.
        sphere->setLayerVisible(1, false);
        const int raw = countColour(sphere->view()->frame(), QColor(237, 125, 33));
        sphere->setLayerVisible(1, true);
        sphere->setLayerVisible(0, false);
        const int corrected = countColour(sphere->view()->frame(), QColor(31, 102, 204));
        sphere->setLayerVisible(1, false);
        const QImage sphereOnly = sphere->view()->frame();
        const int grey = countColour(sphereOnly, QColor(230, 231, 233), 20);
        const int white = countColour(sphereOnly, QColor(255, 255, 255), 6);
        sphere->setLayerVisible(2, false);
        const QImage empty = sphere->view()->frame();
        const int whiteEmpty = countColour(empty, QColor(255, 255, 255), 6);
        qInfo(
            "sphere view %dx%d: %d raw (orange) and %d corrected (blue) pixels; sphere %d grey "
            "pixels; white %d -> %d "
            "without the sphere; frame %.1f ms",
            all.width(), all.height(), raw, corrected, grey, white, whiteEmpty,
            sphere->view()->lastRenderMs());
        QVERIFY(raw > 60);  // a few dozen distinct orientations, 4-pixel points
        QVERIFY(corrected > 60);
        QVERIFY(whiteEmpty > white + 5000);  // the sphere covered that much
        for (int layer = 0; layer < 3; ++layer)
            sphere->setLayerVisible(layer, true);
        sphere->setColouring(SphereView::Colouring::Residual);
        QCOMPARE(sphere->legendTitle(), QString("||v|| - 1 (mg)"));
        // The points change colour: count the pixels that differ from the layer colouring.
        const QImage residual = sphere->view()->frame();
        int recoloured = 0;
        for (int y = 0; y < all.height(); ++y)
            for (int x = 0; x < all.width(); ++x)
                recoloured += residual.pixel(x, y) != all.pixel(x, y);
        QVERIFY2(recoloured > corrected,
                 qPrintable(QString("%1 pixels recoloured").arg(recoloured)));
        sphere->setColouring(SphereView::Colouring::Temperature);
        sphere->view()->frame();  // the pending render, before the grab
        window_->grab().save(
            QDir(QCoreApplication::applicationDirPath()).filePath("calibrated_window.png"));
        sphere->setColouring(SphereView::Colouring::Layer);
    }

    // The residual view: ||v|| - 1 before and after, against temperature and time; the
    // fit flattens what the temperature drift and the offsets put there.
    void theResidualViewShowsBeforeAndAfter() {
        ResidualPlot* r = window_->residuals();
        showDockOf(r);  // its tab, behind the sphere's
        const int still = static_cast<int>(session()->still().windows.size());
        QVERIFY(r->pointCount(false) > 0 && r->pointCount(false) <= ResidualPlot::kMostPoints);
        QCOMPARE(r->pointCount(true), r->pointCount(false));
        if (still > ResidualPlot::kMostPoints) QVERIFY(r->title().startsWith("Every"));
        // Before: tens of mg; after: within a few mg (the fit's error after is 0.2 mg).
        const auto spread = [](const QScatterSeries* s) {
            double sum = 0;
            for (const QPointF& p : s->points())
                sum += std::fabs(p.y());
            return sum / s->count();
        };
        const auto series = r->chartView()->chart()->series();
        const double before = spread(static_cast<QScatterSeries*>(series[0])),
                     after = spread(static_cast<QScatterSeries*>(series[1]));
        qInfo("residuals: mean |.| %.2f mg before, %.2f mg after", before, after);
        QVERIFY(before > 10 && after < 1);
        QVERIFY(series[1]->name().contains("corrected"));
        r->setAgainst(ResidualPlot::Against::Time);
        QCOMPARE(r->pointCount(true), r->pointCount(false));
        r->setAgainst(ResidualPlot::Against::Temperature);
        showDockOf(window_->sphere());
    }

    // Hidden behind the sphere's tab, the residual view is not rebuilt at each threshold
    // step (its markers took most of a drag's frame); shown, it has the selection of the
    // moment, and while shown it follows each step.
    void aHiddenResidualViewCatchesUpWhenShown() {
        ResidualPlot* r = window_->residuals();
        showDockOf(window_->sphere());
        QVERIFY(!r->onScreen());
        const double thresholdMg = session()->stillness().sdThresholdG * 1000;
        const int before = r->pointCount(false);
        session()->setThresholdMg(thresholdMg / 3);
        QCOMPARE(r->pointCount(false), before);  // not rebuilt while hidden
        showDockOf(r);
        QVERIFY(r->onScreen());
        const int shown = r->pointCount(false);
        r->rebuild();
        QCOMPARE(shown, r->pointCount(false));  // what a rebuild now gives
        QVERIFY(shown != before);               // the stricter threshold's windows
        session()->setThresholdMg(thresholdMg);
        QCOMPARE(r->pointCount(false), before);  // shown: rebuilt at once
        showDockOf(window_->sphere());
        session()->calibrate();  // the tests after need a result of these settings
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
    }

    // A 25 mg miscalibration is about 3 px at true scale: the residuals x20 show it.
    void residualsCanBeExaggerated() {
        SphereView* sphere = window_->sphere();
        QCOMPARE(sphere->layerLegend(), QString("orange: raw   blue: corrected"));
        sphere->setLayerVisible(1, false);
        const QImage plain = sphere->view()->frame();
        sphere->setResidualScale(20);
        const QImage exaggerated = sphere->view()->frame();
        QVERIFY(sphere->layerLegend().contains("×20"));
        int moved = 0;
        for (int y = 0; y < plain.height(); ++y)
            for (int x = 0; x < plain.width(); ++x)
                moved += plain.pixel(x, y) != exaggerated.pixel(x, y);
        qInfo("residuals x20: %d pixels changed", moved);
        QVERIFY(moved > 200);
        sphere->setResidualScale(1);
        sphere->setLayerVisible(1, true);
        QCOMPARE(sphere->pointCount(0), static_cast<int>(session()->still().windows.size()));
    }

    void draggingRotatesTheCameraAndDrawsFewerPoints() {
        SphereView* sphere = window_->sphere();
        VtkView* view = sphere->view();
        const QImage before = view->frame();
        QSignalSpy moving(view, &VtkView::interactionChanged);
        const QPoint from = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
        for (int step = 1; step <= 5; ++step) {
            QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(12 * step, 4 * step)),
                             view->mapToGlobal(QPointF(from)), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QCoreApplication::sendEvent(view, &move);
        }
        QVERIFY(view->interacting());
        const QImage dragged = view->frame();
        const int previewBlue = countColour(dragged, QColor(31, 102, 204));
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, from + QPoint(60, 20));
        QVERIFY(!view->interacting());
        QCOMPARE(moving.size(), 2);  // started, then ended
        const QImage after = view->frame();
        int changed = 0;
        for (int y = 0; y < before.height(); ++y)
            for (int x = 0; x < before.width(); ++x)
                changed += before.pixel(x, y) != after.pixel(x, y);
        const int fullBlue = countColour(after, QColor(31, 102, 204));
        qInfo("drag: %d pixels changed; %d blue pixels while moving, %d after", changed,
              previewBlue, fullBlue);
        QVERIFY(changed > 2000);  // the camera turned
        QVERIFY(previewBlue > 20);
        QVERIFY(previewBlue <= fullBlue);
        sphere->resetCamera();
    }

    void pickingLinksTheSphereAndTheTimePlots() {
        SphereView* sphere = window_->sphere();
        sphere->setLayerVisible(1, false);  // pick among the raw points
        sphere->view()->frame();
        // Find a raw point that is not hidden behind others: try a few.
        bool picked = false;
        for (int i = 0; i < sphere->pointCount(0) && !picked;
             i += std::max(1, sphere->pointCount(0) / 40)) {
            const QPoint at = sphere->screenPosition(0, i);
            if (!sphere->view()->rect().contains(at)) continue;
            session()->selectWindow(-1);
            QTest::mouseClick(sphere->view(), Qt::LeftButton, Qt::NoModifier, at);
            const int w = session()->selectedWindow();
            if (w < 0) continue;
            picked = true;
            // Its window is now in view in the time plots.
            const Window& win = session()->features().windows[static_cast<std::size_t>(w)];
            QVERIFY(window_->viewRange()->startS() <= win.startS &&
                    win.startS < window_->viewRange()->endS());
            QVERIFY(window_->viewRange()->spanS() < 3600);
        }
        QVERIFY2(picked, "no point could be picked");
        sphere->setLayerVisible(1, true);
        // The other way: a click on a still window in the time plot marks it on the sphere.
        window_->viewRange()->reset();
        TimePlot* plot = window_->timePlot();
        const int still =
            static_cast<int>(session()->still().windows[session()->still().windows.size() / 2]);
        const Window& target = session()->features().windows[static_cast<std::size_t>(still)];
        window_->viewRange()->show(target.startS - 60, target.startS + 70);
        const int x = static_cast<int>(plot->xAt(target.startS + 5));
        QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier,
                          QPoint(x, static_cast<int>(plot->plotArea().center().y())));
        QCOMPARE(session()->selectedWindow(), still);
    }

    void coefficientsSaveAndLoad() {
        const QString json = dir_.filePath("coefficients.json"),
                      csv = dir_.filePath("coefficients.csv");
        QVERIFY(window_->saveCoefficients(json));
        QVERIFY(window_->saveCoefficients(csv));
        const CoefficientRecord fromJson = readCoefficients(json.toStdString());
        const CoefficientRecord fromCsv = readCoefficients(csv.toStdString(), "two-days.cwa");
        const Coefficients applied = session()->applied();
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(fromJson.coefficients.scale[a], applied.scale[a]);
            QVERIFY(std::fabs(fromCsv.coefficients.scale[a] - applied.scale[a]) < 1e-9);
            QVERIFY(std::fabs(fromCsv.coefficients.offsetG[a] - applied.offsetG[a]) < 1e-9);
        }
        QVERIFY(session()->loadCoefficients(csv));
        QCOMPARE(session()->source(), Session::Source::Given);
        QVERIFY(session()->effective().accepted);
        QVERIFY(window_->results()->verdict().contains("<b>Applied: coefficients from"));
        QVERIFY(std::fabs(session()->effective().errorAfterMg - session()->result()->errorAfterMg) <
                1e-3);
        // The same coefficients said to be of another device: refused, as the command line refuses
        // them.
        std::ifstream saved(json.toStdString());
        nlohmann::json other = nlohmann::json::parse(saved);
        QVERIFY(!other["serial"].get<std::string>().empty());
        other["serial"] = "another-" + other["serial"].get<std::string>();
        const QString otherPath = dir_.filePath("other-device.json");
        test::writeText(otherPath.toStdString(), other.dump());
        QVERIFY(session()->loadCoefficients(otherPath));
        QVERIFY(!session()->effective().accepted);
        QVERIFY(hasFinding(session()->effective().findings, finding::kOtherDevice));
        QVERIFY(session()->applied().isIdentity());
        QVERIFY2(window_->results()->verdict().contains("another device"),
                 qPrintable(window_->results()->verdict()));
        session()->clearFileCoefficients();
        QCOMPARE(session()->source(), Session::Source::Fit);
        // Rejecting an accepted fit applies identity.
        window_->results()->rejectButton()->click();
        QVERIFY(session()->applied().isIdentity());
        // One statement of what is applied: rejected, and the fit's own verdict as history.
        const QString rejected = window_->results()->verdict();
        QVERIFY(rejected.contains("<b>Rejected by the user: identity is applied.</b>"));
        QVERIFY(rejected.contains("The fit had passed the checks"));
        QVERIFY(!rejected.contains("Accepted:") && rejected.contains("#cf222e"));
        // And the sphere no longer calls the blue points corrected.
        QTRY_VERIFY(window_->sphere()->layerLegend().contains("the fit you rejected, not applied"));
        window_->results()->rejectButton()->click();
        QVERIFY(!session()->applied().isIdentity());
    }

    void exportsTheCorrectedRecordingInTheBackground() {
        QVERIFY(!session()->applied().isIdentity());
        const QString path = dir_.filePath("two-days.corrected.csv");
        QSignalSpy exported(session(), &Session::exported);
        window_->exportCorrected(path);
        QVERIFY(session()->busy());
        QVERIFY(!QFileInfo::exists(path));  // nothing there until it is complete
        QVERIFY(waitIdle());
        QCOMPARE(exported.size(), 1);
        QCOMPARE(exported[0][0].toString(), path);
        // What the core writes from the file itself: the same temperatures, times within
        // the store's tolerance (the file's last decimal), values within a few µg (the
        // store keeps temperature to 0.01 °C, which moves the temperature term by up to
        // 0.005 °C times its slope).
        const std::string core = dir_.filePath("core.corrected.csv").toStdString();
        auto reader = openRecording(session()->path().toStdString());
        writeCorrected(*reader, session()->applied(), core);
        QFile a(path), b(QString::fromStdString(core));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readLine(), b.readLine());  // the header
        double worstG = 0, worstS = 0;
        std::size_t lines = 0;
        while (!a.atEnd() && !b.atEnd()) {
            const QList<QByteArray> x = a.readLine().trimmed().split(','),
                                    y = b.readLine().trimmed().split(',');
            QCOMPARE(x.size(), 5);
            worstS = std::max(worstS, std::fabs(parseIsoDateTime(x[0].toStdString())->seconds -
                                                parseIsoDateTime(y[0].toStdString())->seconds));
            QCOMPARE(x[4], y[4]);  // temperature
            for (int axis = 1; axis <= 3; ++axis)
                worstG = std::max(worstG, std::fabs(x[axis].toDouble() - y[axis].toDouble()));
            ++lines;
        }
        QVERIFY(a.atEnd() && b.atEnd());
        qInfo(
            "GUI export: %zu samples; worst difference from the core's export of the file: %.1g g, "
            "%.1g s",
            lines, worstG, worstS);
        QVERIFY(worstS <= 2.01e-5);  // the tolerance, and half a last decimal of rounding each
        QCOMPARE(lines, std::size_t(simulation_.days * 86400 * simulation_.rateHz));
        QVERIFY(worstG <= 2.01e-5);

        // The dialog's third form, chosen by the name: a NumPy array of every sample.
        const QString npy = dir_.filePath("two-days.corrected.npy");
        window_->exportCorrected(npy);
        QVERIFY(waitIdle());
        QFile array(npy);
        QVERIFY(array.open(QIODevice::ReadOnly));
        QVERIFY(array.read(6) == QByteArray("\x93NUMPY"));
        QCOMPARE(array.size(), qint64(192 + lines * 24));  // the header, then 24 bytes a sample
        // The fourth, HDF5: its signature, and room for every sample's 24 bytes.
        const QString h5 = dir_.filePath("two-days.corrected.h5");
        window_->exportCorrected(h5);
        QVERIFY(waitIdle());
        QFile hdf5(h5);
        QVERIFY(hdf5.open(QIODevice::ReadOnly));
        QVERIFY(hdf5.read(8) == QByteArray("\x89HDF\r\n\x1a\n"));
        QVERIFY(hdf5.size() > qint64(lines * 24));
    }

    void aCancelledExportLeavesNoFile() {
        const QString folder = dir_.filePath("cancelled");
        QDir().mkpath(folder);
        window_->exportCorrected(folder + "/out.csv.gz");
        QVERIFY(session()->busy());
        QTest::qWait(30);
        session()->cancel();
        QVERIFY(waitIdle());
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }

    // A write the system refuses (a file-size limit, as a full disk would) during the
    // corrected export and the report: the error box names the file and the reason, the
    // folder holds nothing half-written, and the recording is as it was.
    void writeFailuresLeaveNothingAndSayWhy() {
        const QString folder = dir_.filePath("refused");
        QDir().mkpath(folder);
        const QByteArray inputBefore = test::sha256(session()->path());
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit unlimited{};
        getrlimit(RLIMIT_FSIZE, &unlimited);
        const rlimit small{256 << 10, unlimited.rlim_max};
        QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
        window_->exportCorrected(folder + "/two-days.corrected.csv");
        QVERIFY(waitIdle());
        const bool reportWritten = window_->exportReport(folder + "/two-days.report.png");
        QVERIFY(setrlimit(RLIMIT_FSIZE, &unlimited) == 0);
        QVERIFY(!reportWritten);
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        QVERIFY2(window_->errorBox()->text().contains("two-days.report.png") &&
                     window_->errorBox()->text().contains("File too large"),
                 qPrintable(window_->errorBox()->text()));
        window_->errorBox()->close();
        QVERIFY2(QDir(folder).entryList(QDir::Files | QDir::Hidden).isEmpty(),
                 qPrintable(QDir(folder).entryList(QDir::Files | QDir::Hidden).join(", ")));
        QCOMPARE(test::sha256(session()->path()), inputBefore);
        // The export's own failure was shown first (the report's replaced it): check it alone.
        QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
        window_->exportCorrected(folder + "/two-days.corrected.csv");
        QVERIFY(waitIdle());
        QVERIFY(setrlimit(RLIMIT_FSIZE, &unlimited) == 0);
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        QVERIFY2(window_->errorBox()->text().contains("two-days.corrected.csv") &&
                     window_->errorBox()->text().contains("File too large"),
                 qPrintable(window_->errorBox()->text()));
        window_->errorBox()->close();
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }

    void exportsTheReport() {
        const QString path = dir_.filePath("two-days.report.png");
        QVERIFY(window_->exportReport(path));
        const QImage image(path);
        QCOMPARE(image.size(), QSize(1600, 1200));
        const FileCalibration shown = session()->snapshot();
        QCOMPARE(image.text("verdict"), QString("accepted"));
        QCOMPARE(image.text("still_windows"), QString::number(shown.still.windows.size()));
        QCOMPARE(image.text("error_after_mg"), QString::number(shown.result.errorAfterMg, 'f', 2));
        QVERIFY(image.text("scale_x").startsWith(
            QString::number(shown.result.coefficients.scale[0], 'f', 5)));
    }

    // After a threshold change without a new fit, a report would mix two states (the
    // header and histogram at 14 mg, the coefficients and verdict of the 13 mg fit): it
    // is refused, and the choice offered calibrates first.
    void aStaleReportIsNeverWritten() {
        window_->thresholdBox()->setValue(14);
        QVERIFY(session()->resultStale());
        const QString path = dir_.filePath("stale.report.png");
        QVERIFY(!window_->exportReport(path));
        QVERIFY(!QFileInfo::exists(path));
        QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
        QVERIFY2(window_->errorBox()->text().contains("not written") &&
                     window_->errorBox()->text().contains("Calibrate again"),
                 qPrintable(window_->errorBox()->text()));
        window_->errorBox()->close();
        window_->calibrateThenExportReport(path);
        QVERIFY(waitIdle());
        QTRY_VERIFY(QFileInfo::exists(path));
        QVERIFY(!session()->resultStale());
        const QImage image(path);
        QCOMPARE(image.text("threshold_mg"), QString("14"));
        QCOMPARE(image.text("still_windows"), QString::number(session()->still().windows.size()));
        QCOMPARE(image.text("error_after_mg"),
                 QString::number(session()->result()->errorAfterMg, 'f', 2));
        window_->thresholdBox()->setValue(13);
        // Not F5: after the error box the offscreen platform passes the window no shortcut.
        session()->calibrate();
        QVERIFY(waitIdle());
        QVERIFY(!session()->resultStale());
    }

    // Reject applies identity in everything the window writes: the JSON, GGIR's row, the
    // corrected recording and the report. Accept again, and the fit is back.
    void aRejectedFitIsInNoOutput() {
        QVERIFY(!session()->resultStale());
        QVERIFY(!session()->applied().isIdentity());
        window_->results()->rejectButton()->click();
        QVERIFY(session()->applied().isIdentity());
        const QString json = dir_.filePath("rejected.json"), csv = dir_.filePath("rejected.csv"),
                      png = dir_.filePath("rejected.report.png"),
                      corrected = dir_.filePath("rejected.corrected.csv");
        QVERIFY(window_->saveCoefficients(json));
        QVERIFY(window_->saveCoefficients(csv));
        std::ifstream saved(json.toStdString());
        const nlohmann::json j = nlohmann::json::parse(saved);
        QCOMPARE(j["accepted"].get<bool>(), false);
        QCOMPARE(j["findings"][0]["code"].get<std::string>(),
                 std::string(finding::kRejectedByUser));
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(j["applied"]["offset_g"][a].get<double>(), 0.0);
            QCOMPARE(j["applied"]["scale"][a].get<double>(), 1.0);
        }
        const CoefficientRecord row = readCoefficients(csv.toStdString(), "two-days.cwa");
        QVERIFY(row.coefficients.isIdentity());
        QVERIFY2(window_->exportReport(png),
                 qPrintable(window_->errorBox() ? window_->errorBox()->text() : QString()));
        const QImage image(png);
        QCOMPARE(image.text("verdict"), QString("refused"));  // the fit's figures, not applied
        // Exporting asks first whether to export the values unchanged; the export itself
        // is the session's, given what is applied.
        session()->exportCorrected(corrected, session()->applied());
        QVERIFY(waitIdle());
        auto reader = openRecording(session()->path().toStdString());
        const std::string raw = dir_.filePath("raw.corrected.csv").toStdString();
        writeCorrected(*reader, Coefficients{}, raw);
        QFile a(corrected), b(QString::fromStdString(raw));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readLine(), b.readLine());
        QCOMPARE(a.readLine(), b.readLine());  // the first sample, unchanged
        window_->results()->rejectButton()->click();
        QVERIFY(!session()->applied().isIdentity());
    }

    // A fit refused by one rule alone (an x offset of 0.45 g, beyond ±0.41 g) in the
    // window: its coefficients shown, never applied, nor saved as applied. (It opens
    // another recording: the last test.)
    void aRefusedFitIsShownAndNotApplied() {
        SimulationOptions o;
        o.days = 2;
        o.rateHz = 10;
        o.truth.offsetG = {0.45, 0.01, -0.02};
        const QString path = dir_.filePath("offset.csv");
        writeSimulatedCsv(o, path.toStdString());
        window_->open(path);
        QVERIFY(waitIdle());
        QCOMPARE(session()->path(), path);
        session()->calibrate();
        QVERIFY(waitIdle());
        const CalibrationResult& r = session()->effective();
        QVERIFY(r.fitted && !r.accepted);
        QVERIFY(hasFinding(r.findings, finding::kOffsetImplausible));
        QVERIFY(std::fabs(session()->result()->coefficients.offsetG[0] - 0.45) < 0.02);
        QVERIFY(session()->applied().isIdentity());
        QVERIFY2(window_->results()->verdict().contains("Refused"),
                 qPrintable(window_->results()->verdict()));
        QTRY_VERIFY(window_->sphere()->layerLegend().contains("the refused fit, not applied"));
        const QString json = dir_.filePath("offset.json");
        QVERIFY(window_->saveCoefficients(json));
        QVERIFY(readCoefficients(json.toStdString()).coefficients.isIdentity());
    }

    void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    CalibrationGuiTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_calibration_gui.moc"
