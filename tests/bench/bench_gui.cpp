// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the GUI on a simulated week at 100 Hz (.cwa): time from opening to the
// first plot (drawn while the file is read) and to all data read, memory once loaded, and the time
// from a threshold change (or a zoom) to repainted plots. Prints figures; asserts nothing about
// time.
//
//   accelcal-bench-gui [--quick] [--work DIR]      (QT_QPA_PLATFORM=offscreen works)
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <vector>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "gui_bench.h"
#include "main_window.h"
#include "sd_histogram.h"
#include "sd_plot.h"
#include "session.h"
#include "sphere_view.h"
#include "time_chart_view.h"
#include "time_plot.h"
#include "view_range.h"
#include "vtk_view.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

// Paints a plot now into an image, whatever the window system would have repainted.
void paint(QWidget* w) {
    (void)w->grab();
}

void repaintAll(MainWindow& w) {
    paint(w.timePlot());
    paint(w.sdPlot());
    paint(w.histogram());
}

struct Stats {
    double mean = 0, worst = 0;
};
template <typename F>
Stats timeEach(int n, F f) {
    Stats s;
    for (int i = 0; i < n; ++i) {
        QElapsedTimer t;
        t.start();
        f(i);
        const double ms = t.nsecsElapsed() / 1e6;
        s.mean += ms / n;
        s.worst = std::max(s.worst, ms);
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    useRecordingClock();
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName("accelcal-bench");
    const auto [quick, work] = bench::guiBenchArgs(app);
    const double days = quick ? 0.05 : 7;
    const QString path =
        QDir(work).filePath(QString("bench-%1h-100hz.cwa").arg(static_cast<int>(days * 24)));
    if (!QFileInfo::exists(path)) {
        SimulationOptions o;
        o.days = days;
        o.rateHz = 100;
        SimulatedRecording source(o);
        test::writeCwa(source, path.toStdString());
    }
    std::printf("accelcal GUI benchmark%s: %s (%.0f MB), platform %s\n", quick ? " (quick)" : "",
                qPrintable(QFileInfo(path).fileName()), QFileInfo(path).size() / 1e6,
                qPrintable(app.platformName()));
    const double rssBefore = bench::residentMb();
    MainWindow window;
    window.resize(1600, 1000);
    window.show();
    app.processEvents();

    QElapsedTimer clock;
    bool loaded = false;
    qint64 readMs = 0;
    QObject::connect(window.session(), &Session::recordingChanged, [&] {
        readMs = clock.elapsed();
        loaded = true;
    });
    // The first plot comes while the file is read: the preview, painted when it is shown.
    double firstPreviewMs = -1, previewShownFraction = 0;
    int previews = 0;
    QObject::connect(window.session(), &Session::previewed, [&] {
        const auto preview = window.session()->loadPreview();
        if (!preview) return;
        ++previews;
        if (firstPreviewMs >= 0) return;
        paint(window.timePlot());
        firstPreviewMs = clock.nsecsElapsed() / 1e6;
        const LoadPreview::Snapshot p = preview->snapshot();
        previewShownFraction = (p.timeS.back() - p.firstS) / (p.expectedEndS - p.firstS);
    });
    clock.start();
    window.open(path);
    while (!loaded)
        app.processEvents(QEventLoop::WaitForMoreEvents, 50);
    // The data are read (with features and overview); now the first plot.
    QElapsedTimer plot;
    plot.start();
    app.processEvents();
    repaintAll(window);
    const double firstPlotMs = plot.nsecsElapsed() / 1e6;
    const double rss = bench::residentMb();
    const auto recording = window.session()->recording();
    std::printf("open -> first plot painted (the part read so far, %.0f %% of the span): %.2f s\n",
                100 * previewShownFraction, firstPreviewMs / 1000.0);
    std::printf("  the plot grew %d times while reading\n", previews);
    std::printf("open -> data read (samples, features, overview): %.2f s\n", readMs / 1000.0);
    std::printf("data read -> first plot painted: %.0f ms\n", firstPlotMs);
    std::printf(
        "memory once loaded: %.0f MB resident (%.0f MB before; recording %.0f MB for %.1f M "
        "samples)\n",
        rss, rssBefore, recording->bytes() / 1e6, recording->store.size() / 1e6);
    const SampleStore& store = recording->store;
    std::printf("  of which x, y, z %.0f MB: %.0f %% of their pages as 16-bit codes\n",
                (store.x().bytes() + store.y().bytes() + store.z().bytes()) / 1e6,
                100 * std::min({store.x().packedFraction(), store.y().packedFraction(),
                                store.z().packedFraction()}));

    const double thresholds[] = {8, 10, 13, 16, 20, 25, 11, 14};
    const Stats change = timeEach(40, [&](int i) {
        window.session()->setThresholdMg(thresholds[i % 8] + 0.1 * i);
        repaintAll(window);
    });
    std::printf(
        "threshold change -> selection, counters and the three plots repainted: %.1f ms mean, %.1f "
        "ms worst\n",
        change.mean, change.worst);
    const Stats select =
        timeEach(40, [&](int i) { window.session()->setThresholdMg(thresholds[i % 8] + 0.1 * i); });
    const Stats timePaint = timeEach(20, [&](int) { paint(window.timePlot()); });
    const Stats sdPaint = timeEach(20, [&](int) { paint(window.sdPlot()); });
    const Stats histogramPaint = timeEach(20, [&](int) { paint(window.histogram()); });
    std::printf("  (time plot %dx%d, SD plot %dx%d, histogram %dx%d)\n", window.timePlot()->width(),
                window.timePlot()->height(), window.sdPlot()->width(), window.sdPlot()->height(),
                window.histogram()->width(), window.histogram()->height());
    std::printf(
        "  of which: selection and counters %.1f ms; repaint time plot %.1f, SD plot %.1f, "
        "histogram %.1f ms\n",
        select.mean, timePaint.mean, sdPaint.mean, histogramPaint.mean);
    ViewRange* range = window.viewRange();
    const Stats zoom = timeEach(20, [&](int i) {
        range->zoomAround((range->fullStartS() + range->fullEndS()) / 2, i < 10 ? 0.5 : 2.0);
        app.processEvents();
        repaintAll(window);
    });
    std::printf("zoom step (x2) -> plots rebuilt and repainted: %.1f ms mean, %.1f ms worst\n",
                zoom.mean, zoom.worst);
    range->reset();
    const Stats pan = timeEach(20, [&](int i) {
        range->show(range->fullStartS() + i * 3600, range->fullStartS() + i * 3600 + 6 * 3600);
        app.processEvents();
        repaintAll(window);
    });
    std::printf("pan over 6 h views -> plots rebuilt and repainted: %.1f ms mean, %.1f ms worst\n",
                pan.mean, pan.worst);
    // Calibrate -> results shown (fit in the worker, results panel and sphere rebuilt), for
    // each method, on the simulation's still windows and then on every window.
    for (const double thresholdMg : {13.0, 1000.0}) {
        window.session()->setThresholdMg(thresholdMg);
        app.processEvents();
        for (const FitMethod method : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust}) {
            window.session()->setMethod(method);
            QElapsedTimer t;
            t.start();
            window.session()->calibrate();
            while (window.session()->busy())
                app.processEvents(QEventLoop::WaitForMoreEvents, 5);
            app.processEvents();
            repaintAll(window);
            (void)window.sphere()->view()->frame();
            std::printf(
                "Calibrate -> results shown, %s on %zu still windows: %.0f ms (%d iterations)\n",
                methodName(method), window.session()->still().windows.size(),
                t.nsecsElapsed() / 1e6,
                window.session()->result() ? window.session()->result()->iterations : -1);
        }
    }
    // The sphere view: the still means (raw and corrected) of every window, rotating.
    SphereView* sphere = window.sphere();
    sphere->rebuild();
    app.processEvents();
    vtkCamera* camera = sphere->view()->renderer()->GetActiveCamera();
    const auto rotate = [&](int) {
        camera->Azimuth(6);
        (void)sphere->view()->frame();  // renders now and reads the frame back
    };
    const Stats still = timeEach(10, rotate);
    sphere->view()->setInteracting(true);  // as while the mouse drags
    const Stats moving = timeEach(30, rotate);
    sphere->view()->setInteracting(false);
    std::printf(
        "sphere view %dx%d, %d raw + %d corrected points: %.1f ms a frame (%.1f worst) with every "
        "point; "
        "%.1f ms (%.1f worst) while the camera moves\n",
        sphere->view()->width(), sphere->view()->height(), sphere->pointCount(0),
        sphere->pointCount(1), still.mean, still.worst, moving.mean, moving.worst);
    // What keeping the preview costs the reading: loadRecording alone, with and without
    // one, alternated in this process.
    if (!quick) {
        window.close();
        double withMs = 0, withoutMs = 0;
        for (int pair = 0; pair < 3; ++pair)
            for (const bool withPreview : {false, true}) {
                LoadPreview preview;
                QElapsedTimer t;
                t.start();
                (void)loadRecording(path.toStdString(), {}, {}, {}, 0,
                                    withPreview ? &preview : nullptr);
                (withPreview ? withMs : withoutMs) += t.nsecsElapsed() / 3e6;
            }
        std::printf(
            "loadRecording with the preview kept: %.2f s, without: %.2f s (%.3fx), mean of 3\n",
            withMs / 1000, withoutMs / 1000, withMs / withoutMs);
    }
    return 0;
}
