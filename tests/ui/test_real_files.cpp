// SPDX-License-Identifier: GPL-3.0-or-later
// Every real recording of ../shared/data opened in one main window, one after the other,
// on a laptop's 1366 x 768 screen, as a researcher would: the layout settles within a
// second and then stays (no widget is resized while the application is idle), both time
// plots have the same plot-area edges, the window never needs more than 1280 px, the
// traces are painted inside still stretches, and a gap is painted as a gap. A file that
// cannot be read says so, naming it, and the window goes on.
#include <QtTest>

#include <QDirIterator>
#include <QDockWidget>

#include "accelcal/simulate.h"
#include "device_writers.h"
#include "main_window.h"
#include "overlay_bands.h"
#include "sd_plot.h"
#include "session.h"
#include "still_shading.h"
#include "test_support.h"
#include "time_plot.h"
#include "view_range.h"
#include "wait_idle.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

// Resize events of the window's widgets while it should be idle.
class ResizeCounter : public QObject {
public:
    explicit ResizeCounter(QWidget* window) : window_(window) { qApp->installEventFilter(this); }
    ~ResizeCounter() override { qApp->removeEventFilter(this); }
    int count = 0;
    QStringList who;

protected:
    bool eventFilter(QObject* o, QEvent* e) override {
        if (e->type() == QEvent::Resize && o->isWidgetType() &&
            static_cast<QWidget*>(o)->window() == window_) {
            ++count;
            if (who.size() < 5) who << o->metaObject()->className();
        }
        return false;
    }

private:
    QWidget* window_;
};

// Pixels within [x0, x1) of the image close to one of the colours.
int pixelsLike(const QImage& image, int x0, int x1, int y0, int y1,
               const std::vector<QColor>& colours, int tolerance = 70) {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x) {
            const QColor p = image.pixelColor(x, y);
            for (const QColor& c : colours)
                if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
                        std::abs(p.blue() - c.blue()) <
                    tolerance) {
                    ++n;
                    break;
                }
        }
    return n;
}

const std::vector<QColor> kTraceColours = {QColor(214, 39, 40), QColor(44, 160, 44),
                                           QColor(31, 119, 180)};
const std::vector<QColor> kSdColour = {QColor(70, 70, 70)};

}  // namespace

class RealFilesTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<MainWindow> window_;
    int widest_ = 0;

    bool waitIdle(int ms = 60000) { return test::waitUntilIdle(*window_->session(), ms); }

    // The checks a recording shown in the window must pass.
    void checkShown(const QString& name) {
        // The layout settles within a second of the recording appearing, and then stays.
        QTest::qWait(1000);
        {
            ResizeCounter resizes(window_.get());
            QTest::qWait(1500);
            QVERIFY2(resizes.count == 0, qPrintable(QString("%1: %2 resizes while idle (%3)")
                                                        .arg(name)
                                                        .arg(resizes.count)
                                                        .arg(resizes.who.join(", "))));
        }
        TimePlot* time = window_->timePlot();
        SdPlot* sd = window_->sdPlot();
        QCOMPARE(time->plotArea().left(), sd->plotArea().left());
        QCOMPARE(time->plotArea().right(), sd->plotArea().right());
        QVERIFY2(time->plotArea().height() > 80 && sd->plotArea().height() > 60,
                 qPrintable(QString("%1: plots %2 and %3 px high")
                                .arg(name)
                                .arg(time->plotArea().height())
                                .arg(sd->plotArea().height())));
        const int minimum = window_->minimumSizeHint().width();
        if (minimum > 1280)
            for (QDockWidget* d : window_->findChildren<QDockWidget*>())
                qInfo("  %s needs %d px", qPrintable(d->objectName()),
                      d->minimumSizeHint().width());
        widest_ = std::max(widest_, minimum);
        QVERIFY2(minimum <= 1280,
                 qPrintable(QString("%1: the window needs %2 px").arg(name).arg(minimum)));
        QVERIFY2(
            window_->width() <= 1366,
            qPrintable(QString("%1: the window is %2 px wide").arg(name).arg(window_->width())));
        // Inside still stretches the traces are painted, in both plots.
        for (TimeChartView* plot :
             {static_cast<TimeChartView*>(time), static_cast<TimeChartView*>(sd)}) {
            const auto bands = plot->shading()->bands();
            if (bands.empty()) continue;
            const auto widest =
                *std::max_element(bands.begin(), bands.end(), [](const auto& a, const auto& b) {
                    return a.second - a.first < b.second - b.first;
                });
            if (widest.second - widest.first < 3) continue;
            const QImage image = plot->grab().toImage();
            const QRectF a = plot->plotArea();
            const int traced =
                pixelsLike(image, static_cast<int>(widest.first) + 1,
                           static_cast<int>(widest.second), static_cast<int>(a.top()),
                           static_cast<int>(a.bottom()), plot == time ? kTraceColours : kSdColour);
            QVERIFY2(traced > 0,
                     qPrintable(QString("%1: no trace inside the still band at x %2-%3 of the %4")
                                    .arg(name)
                                    .arg(widest.first)
                                    .arg(widest.second)
                                    .arg(plot == time ? "time plot" : "SD plot")));
        }
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("accelcal-tests");
        QSettings().clear();
        useRecordingClock();
        window_ = std::make_unique<MainWindow>();
        window_->resize(1366, 768);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }

    void everyRealRecording_data() {
        QTest::addColumn<QString>("path");
        const std::string shared = test::sharedDir();
        if (shared.empty()) QSKIP("needs ../shared (set ACCELCAL_SHARED_DIR)");
        QStringList paths;
        QDirIterator it(QString::fromStdString(shared + "/data"),
                        {"*.cwa", "*.bin", "*.gt3x", "*.csv", "*.csv.gz"}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext())
            paths << it.next();
        paths.sort();
        for (const QString& p : paths)
            QTest::newRow(qPrintable(QFileInfo(p).fileName())) << p;
    }
    void everyRealRecording() {
        QFETCH(QString, path);
        const QString name = QFileInfo(path).fileName();
        if (window_->errorBox()) window_->errorBox()->close();
        window_->open(path);
        QVERIFY(waitIdle());
        QTest::qWait(100);
        if (window_->session()->path() != path) {
            // Refused: a message naming the file, and the window goes on.
            QTRY_VERIFY(window_->errorBox() && window_->errorBox()->isVisible());
            QVERIFY2(window_->errorBox()->text().contains(name),
                     qPrintable(window_->errorBox()->text()));
            window_->errorBox()->close();
            return;
        }
        checkShown(name);
    }

    // gt3x2csv's 12-line header (ActiLife's real export with the two lines gt3x2csv adds,
    // docs/formats.md 4b): opened and shown like the export it came from.
    void aGt3x2csvExportOpensInTheWindow() {
        ACCELCAL_SHARED_FILE(source, "data/actigraph_csv/pygt3x_neo.csv");
        QFile in(QString::fromStdString(source));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QList<QByteArray> lines = in.readAll().split('\n');
        lines.insert(10, "Idle Sleep Mode: Disabled\r");
        lines.insert(11, "Sample Rate: 30\r");
        const QString path = dir_.filePath("gt3x2csv.csv");
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(lines.join('\n'));
        out.close();
        if (window_->errorBox()) window_->errorBox()->close();
        window_->open(path);
        QVERIFY(waitIdle());
        QCOMPARE(window_->session()->path(), path);
        QVERIFY(!window_->errorBox() || !window_->errorBox()->isVisible());
        // Read as the header it is: its two lines are the header's, not notes skipped.
        const RecordingInfo& info = window_->session()->recording()->info;
        QCOMPARE(info.format, std::string("actilife-csv"));
        QVERIFY(info.metadata.count("Idle Sleep Mode") == 1);
        QCOMPARE(info.metadata.at("Idle Sleep Mode"), std::string("Disabled"));
        QVERIFY(info.notes.empty());
        checkShown("gt3x2csv.csv");
    }

    // A recording with a 2-hour gap: drawn as a gap, not as two hours of flat lines.
    void aGapIsPaintedAsAGap() {
        SimulationOptions o;
        o.days = 0.5;
        o.rateHz = 25;
        o.seed = 5;
        SimulatedRecording source(o);
        const QString path = dir_.filePath("gap.cwa");
        test::writeCwa(source, path.toStdString(), true,
                       {.gapFromBlock = 5000, .gapS = 2 * 3600.0});
        window_->open(path);
        QVERIFY(waitIdle());
        QCOMPARE(window_->session()->path(), path);
        checkShown("gap.cwa");
        for (TimeChartView* plot : {static_cast<TimeChartView*>(window_->timePlot()),
                                    static_cast<TimeChartView*>(window_->sdPlot())}) {
            const auto gaps = plot->gapBands()->bands();
            QCOMPARE(gaps.size(), std::size_t(1));
            const auto [x0, x1] = gaps.front();
            qInfo("gap from %.0f to %.0f px", x0, x1);
            QVERIFY(x1 - x0 > 20);
            const QImage image = plot->grab().toImage();
            const QRectF a = plot->plotArea();
            QCOMPARE(pixelsLike(image, static_cast<int>(x0) + 2, static_cast<int>(x1) - 2,
                                static_cast<int>(a.top()) + 2, static_cast<int>(a.bottom()) - 2,
                                plot == window_->timePlot() ? kTraceColours : kSdColour, 40),
                     0);
            QVERIFY(pixelsLike(image, static_cast<int>(x0) + 2, static_cast<int>(x1) - 2,
                               static_cast<int>(a.top()) + 2, static_cast<int>(a.bottom()) - 2,
                               {OverlayBands::gapColour()}, 10) > 100);
        }
    }

    // Resized smaller and back (a laptop's screen, then a monitor): the time labels
    // follow both plots' areas, in the same places (Qt Charts once kept the SD plot's
    // labels where the narrower window had them).
    void resizingKeepsTheAxesInStep() {
        window_->resize(1200, 760);
        QTest::qWait(300);
        window_->resize(1366, 768);
        QTest::qWait(500);
        // The rightmost dark (label) pixel under each plot area.
        const auto lastLabelX = [](TimeChartView* plot) {
            const QImage image = plot->grab().toImage();
            const QRectF a = plot->plotArea();
            int last = -1;
            for (int y = static_cast<int>(a.bottom()) + 4;
                 y < std::min(image.height(), static_cast<int>(a.bottom()) + 24); ++y)
                for (int x = 0; x < image.width(); ++x)
                    if (qGray(image.pixel(x, y)) < 110) last = std::max(last, x);
            return last;
        };
        const int time = lastLabelX(window_->timePlot()), sd = lastLabelX(window_->sdPlot());
        qInfo("the last time label ends at %d px over the acceleration, %d px over the SDs", time,
              sd);
        QVERIFY(time > 0 && sd > 0);
        QVERIFY(std::abs(time - sd) < 25);
    }

    void cleanupTestCase() {
        qInfo("the widest the window needed: %d px", widest_);
        window_.reset();
    }
};

QTEST_MAIN(RealFilesTest)
#include "test_real_files.moc"
