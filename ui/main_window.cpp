#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>

#include <cmath>

#include "accelcal/version.h"
#include "coverage_panel.h"
#include "metadata_panel.h"
#include "sd_histogram.h"
#include "sd_plot.h"
#include "session.h"
#include "time_chart_view.h"
#include "time_plot.h"
#include "view_range.h"

namespace accelcal::ui {

namespace {
constexpr int kRecentFiles = 10;
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle("accelcal");
    setAcceptDrops(true);
    session_ = new Session(this);
    range_ = new ViewRange(this);
    buildLayout();
    buildActions();
    restoreSettings();

    connect(session_, &Session::recordingChanged, this, &MainWindow::recordingChanged);
    connect(session_, &Session::loadFailed, this, &MainWindow::showError);
    connect(session_, &Session::busyChanged, this, [this](bool busy, const QString& what) {
        progress_->setVisible(busy);
        cancel_->setVisible(busy);
        progress_->setValue(0);
        status_->setText(busy ? what : QString());
    });
    connect(session_, &Session::progressed, this, [this](double fraction, const QString& step) {
        progress_->setValue(static_cast<int>(fraction * 1000));
        progress_->setFormat(step + " %p%");
    });
    connect(session_, &Session::selectionChanged, this, [this] {
        const double mg = session_->stillness().sdThresholdG * 1000;
        if (std::abs(threshold_->value() - mg) > 1e-9) {
            const QSignalBlocker block(threshold_);
            threshold_->setValue(mg);
        }
    });
}

MainWindow::~MainWindow() = default;

void MainWindow::buildLayout() {
    timePlot_ = new TimePlot(session_, range_);
    sdPlot_ = new SdPlot(session_, range_);
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(timePlot_);
    splitter->addWidget(sdPlot_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    setCentralWidget(splitter);
    alignTimeAxes({timePlot_, sdPlot_});

    auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    metadata_ = new MetadataPanel(session_);
    histogram_ = new SdHistogram(session_);
    histogram_->setMinimumSize(280, 200);
    coverage_ = new CoveragePanel(session_);
    dock(tr("Recording"), "recording", metadata_, Qt::RightDockWidgetArea);
    dock(tr("Window SDs"), "histogram", histogram_, Qt::RightDockWidgetArea);
    dock(tr("Still windows"), "coverage", coverage_, Qt::RightDockWidgetArea);

    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(260);
    progress_->hide();
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setToolTip(tr("Stop reading (Esc); the recording shown stays."));
    cancel_->hide();
    connect(cancel_, &QPushButton::clicked, session_, &Session::cancel);
    status_ = new QLabel;
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open…"), this, &MainWindow::openDialog);
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open a recording: .cwa, .bin, .gt3x, ActiLife CSV or plain CSV (Ctrl+O)"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* reset = view->addAction(tr("&Whole recording"), range_, &ViewRange::reset);
    reset->setShortcuts({QKeySequence(Qt::Key_Home), QKeySequence(Qt::CTRL | Qt::Key_0)});
    QAction* zoomIn = view->addAction(tr("Zoom &in"), this, [this] { range_->zoomAround((range_->startS() + range_->endS()) / 2, 0.5); });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction* zoomOut = view->addAction(tr("Zoom &out"), this, [this] { range_->zoomAround((range_->startS() + range_->endS()) / 2, 2); });
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    magnitude_ = view->addAction(tr("Vector &magnitude"));
    magnitude_->setCheckable(true);
    magnitude_->setToolTip(tr("Also draw |a| = sqrt(x² + y² + z²)"));
    connect(magnitude_, &QAction::toggled, timePlot_, &TimePlot::setMagnitudeVisible);
    QAction* cancel = new QAction(this);
    cancel->setShortcut(Qt::Key_Escape);
    connect(cancel, &QAction::triggered, session_, &Session::cancel);
    addAction(cancel);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About accelcal"), this, [this] {
        QMessageBox::about(this, tr("About accelcal"),
                           tr("<b>accelcal %1</b><p>Auto-calibration of accelerometer recordings (van Hees et al. "
                              "2014).</p>").arg(ACCELCAL_VERSION));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("main");
    bar->addAction(open);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Threshold ")));
    threshold_ = new QDoubleSpinBox;
    threshold_->setRange(0.5, 1000);
    threshold_->setDecimals(1);
    threshold_->setSingleStep(0.5);
    threshold_->setSuffix(" mg");
    threshold_->setValue(13);
    threshold_->setToolTip(tr("Stillness threshold: a window is still when the SD of each axis is below this (van Hees: "
                              "13 mg). Also set by dragging the red line."));
    connect(threshold_, &QDoubleSpinBox::valueChanged, session_, &Session::setThresholdMg);
    bar->addWidget(threshold_);
    bar->addWidget(new QLabel(tr("  Window ")));
    window_ = new QDoubleSpinBox;
    window_->setRange(2, 120);
    window_->setDecimals(0);
    window_->setSuffix(" s");
    window_->setValue(10);
    window_->setToolTip(tr("Window length: the features are recomputed (in the background) when it changes."));
    connect(window_, &QDoubleSpinBox::valueChanged, session_, &Session::setWindowS);
    bar->addWidget(window_);
    bar->addWidget(new QLabel(tr("  Guard ")));
    guard_ = new QDoubleSpinBox;
    guard_->setRange(0.5, 16);
    guard_->setDecimals(1);
    guard_->setSingleStep(0.5);
    guard_->setSuffix(" g");
    guard_->setValue(2);
    guard_->setToolTip(tr("A still window also needs |mean| below this on every axis, to keep out clipping (GGIR: 2 g)."));
    connect(guard_, &QDoubleSpinBox::valueChanged, session_, &Session::setGuardG);
    bar->addWidget(guard_);
    bar->addSeparator();
    bar->addAction(reset);
    bar->addAction(magnitude_);
}

void MainWindow::openDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open a recording"), lastFolder_,
        tr("Recordings (*.cwa *.cwa.gz *.bin *.gt3x *.csv *.csv.gz *.txt);;All files (*)"));
    if (!path.isEmpty()) open(path);
}

void MainWindow::open(const QString& path) {
    lastFolder_ = QFileInfo(path).absolutePath();
    session_->open(path);
}

void MainWindow::recordingChanged() {
    const auto r = session_->recording();
    const Timeline& tl = session_->features().timeline;
    // The whole recording to the end of its last window, so the time ticks fall evenly.
    const double windowS = session_->features().windowS;
    range_->setFull(tl.firstS, tl.firstS + std::ceil((tl.lastS - tl.firstS) / windowS) * windowS);
    addRecent(session_->path());
    setWindowTitle(tr("%1 – accelcal").arg(QFileInfo(session_->path()).fileName()));
    status_->setText(tr("%1: %2 samples, %3 windows").arg(QFileInfo(session_->path()).fileName()).arg(tl.samples)
                         .arg(session_->features().windows.size()));
}

void MainWindow::showError(const QString& path, const QString& message) {
    if (errorBox_) errorBox_->close();
    errorBox_ = new QMessageBox(QMessageBox::Warning, tr("Cannot open %1").arg(QFileInfo(path).fileName()), message,
                                QMessageBox::Ok, this);
    errorBox_->setInformativeText(session_->hasRecording() ? tr("The recording shown before is still open.") : QString());
    errorBox_->setAttribute(Qt::WA_DeleteOnClose);
    errorBox_->open();  // window-modal, does not block the event loop
}

void MainWindow::addRecent(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(absolute);
    recent_.prepend(absolute);
    while (recent_.size() > kRecentFiles) recent_.removeLast();
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& path : recent_)
        recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { open(path); })->setToolTip(path);
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::restoreSettings() {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    lastFolder_ = s.value("lastFolder").toString();
    recent_ = s.value("recentFiles").toStringList();
    rebuildRecentMenu();
    threshold_->setValue(s.value("thresholdMg", 13.0).toDouble());
    window_->setValue(s.value("windowS", 10.0).toDouble());
    guard_->setValue(s.value("guardG", 2.0).toDouble());
    magnitude_->setChecked(s.value("showMagnitude", false).toBool());
}

void MainWindow::saveSettings() const {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    s.setValue("lastFolder", lastFolder_);
    s.setValue("recentFiles", recent_);
    s.setValue("thresholdMg", threshold_->value());
    s.setValue("windowS", window_->value());
    s.setValue("guardG", guard_->value());
    s.setValue("showMagnitude", magnitude_->isChecked());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    session_->cancel();
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() && event->mimeData()->urls().first().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile()) {
        open(urls.first().toLocalFile());
        event->acceptProposedAction();
    }
}

}  // namespace accelcal::ui
