// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include <cmath>

#include "accelcal/coefficient_files.h"
#include "accelcal/exclusions.h"
#include "accelcal/findings.h"
#include "accelcal/formats.h"
#include "accelcal/option_table.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "accelcal/study.h"
#include "accelcal/version.h"
#include "coverage_panel.h"
#include "csv_import_dialog.h"
#include "metadata_panel.h"
#include "report.h"
#include "residual_plot.h"
#include "results_panel.h"
#include "sd_histogram.h"
#include "sd_plot.h"
#include "session.h"
#include "sphere_view.h"
#include "study_window.h"
#include "time_chart_view.h"
#include "time_plot.h"
#include "view_range.h"

namespace accelcal::ui {

namespace {
constexpr int kRecentFiles = 10;

// "*.gt3x *.cwa *.cwa.gz ...": every format's endings (formats.h), for the open dialog.
QString recordingGlobs() {
    QStringList globs;
    for (const RecordingFormat& format : recordingFormats()) {
        std::vector<std::string> endings = format.extensions;
        endings.insert(endings.end(), format.dialogOnlyExtensions.begin(),
                       format.dialogOnlyExtensions.end());
        for (const std::string& ending : endings)
            if (!globs.contains("*." + QString::fromStdString(ending)))
                globs << "*." + QString::fromStdString(ending);
    }
    return globs.join(' ');
}
}  // namespace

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
    connect(session_, &Session::loadFailed, this, [this](const QString& path) {
        if (path == pendingStudyRow_.first) pendingStudyRow_ = {};
    });
    connect(session_, &Session::taskCancelled, this, [this] { pendingStudyRow_ = {}; });
    connect(session_, &Session::exported, this,
            [this](const QString& path, const QString& summary) {
                status_->setText(tr("Corrected recording written to %1 (%2)").arg(path, summary));
            });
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

namespace {
// A spin box for a number of the option table: its range, decimals, unit and default.
QDoubleSpinBox* numberBox(std::string_view name, double step) {
    const NumberOption& o = numberOption(name);
    auto* box = new QDoubleSpinBox;
    box->setRange(o.min, o.max);
    box->setDecimals(o.decimals);
    box->setSingleStep(step);
    if (!o.unit.empty())
        box->setSuffix(" " + QString::fromUtf8(o.unit.data(), static_cast<int>(o.unit.size())));
    box->setValue(o.defaultValue());
    return box;
}

QString rangeTip(std::string_view name) {
    return " (" + QString::fromStdString(numberOption(name).rangeText()) + ")";
}
}  // namespace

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

    auto dock = [this](const QString& title, const QString& name, QWidget* w,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    metadata_ = new MetadataPanel(session_);
    histogram_ = new SdHistogram(session_);
    histogram_->setMinimumSize(220, 180);
    coverage_ = new CoveragePanel(session_);
    sphere_ = new SphereView(session_);
    results_ = new ResultsPanel(session_);
    QDockWidget* sphereDock =
        dock(tr("Still means on the unit sphere"), "sphere", sphere_, Qt::RightDockWidgetArea);
    // The residuals against temperature or time: a tab beside the sphere.
    residuals_ = new ResidualPlot(session_);
    QDockWidget* residualDock =
        dock(tr("Residuals"), "residuals", residuals_, Qt::RightDockWidgetArea);
    tabifyDockWidget(sphereDock, residualDock);
    connect(residualDock, &QDockWidget::visibilityChanged, residuals_, &ResidualPlot::setOnScreen);
    sphereDock->raise();
    auto* resultsScroll = new QScrollArea;
    resultsScroll->setWidget(results_);
    resultsScroll->setWidgetResizable(true);
    resultsScroll->setFrameShape(QFrame::NoFrame);
    dock(tr("Calibration"), "results", resultsScroll, Qt::RightDockWidgetArea);
    // The recording's details can be long (notes, a file name): they wrap, and scroll.
    auto* metadataScroll = new QScrollArea;
    metadataScroll->setWidget(metadata_);
    metadataScroll->setWidgetResizable(true);
    metadataScroll->setFrameShape(QFrame::NoFrame);
    metadataScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    metadataScroll->setMinimumWidth(220);
    QDockWidget* recording =
        dock(tr("Recording"), "recording", metadataScroll, Qt::BottomDockWidgetArea);
    QDockWidget* sds = dock(tr("Window SDs"), "histogram", histogram_, Qt::BottomDockWidgetArea);
    QDockWidget* still = dock(tr("Still windows"), "coverage", coverage_, Qt::BottomDockWidgetArea);
    splitDockWidget(recording, sds, Qt::Horizontal);
    splitDockWidget(sds, still, Qt::Horizontal);
    // The sphere and the results take the full height on the right: the coefficient
    // table needs it more than the panels below the plots need the width.
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    // While another file is read, the views of the recording shown before are set aside
    // (greyed, and the SD plots empty), so that nothing of it reads as the new file's.
    const auto setAside = [this] {
        const bool reading = session_->loadPreview() != nullptr;
        for (QWidget* w : std::initializer_list<QWidget*>{sdPlot_, histogram_, coverage_, metadata_,
                                                          sphere_, residuals_, results_})
            w->setEnabled(!reading);
    };
    connect(session_, &Session::busyChanged, this, setAside);
    connect(session_, &Session::previewed, this, setAside);
    connect(session_, &Session::recordingChanged, this, setAside);
    connect(results_, &ResultsPanel::calibrateRequested, session_, &Session::calibrate);
    connect(results_, &ResultsPanel::compareRequested, session_, &Session::compareMethods);
    connect(results_, &ResultsPanel::loadRequested, this, &MainWindow::loadCoefficientsDialog);
    connect(results_, &ResultsPanel::saveRequested, this, &MainWindow::saveCoefficientsDialog);
    // The time plots and the sphere show the same window: a click in a plot picks it; a
    // point picked on the sphere brings its window into view.
    for (TimeChartView* plot :
         {static_cast<TimeChartView*>(timePlot_), static_cast<TimeChartView*>(sdPlot_)})
        connect(plot, &TimeChartView::clickedAt, this,
                [this](double t) { session_->selectWindow(session_->windowAt(t)); });
    connect(sphere_, &SphereView::windowPicked, this, [this](int window) {
        const double start = session_->features().windows[static_cast<std::size_t>(window)].startS;
        range_->show(start - 300, start + 300 + session_->features().windowS);
    });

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
    open->setToolTip(
        tr("Open a recording: %1 (Ctrl+O)").arg(QString::fromStdString(formatDescriptions())));
    file->addAction(tr("Open CSV &with options…"), this, &MainWindow::openCsvDialog)
        ->setToolTip(tr("Open a CSV choosing its columns, units, rate and delimiter (remembered "
                        "for files named alike)"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    QAction* study = file->addAction(tr("Open &study…"), this, &MainWindow::openStudyDialog);
    study->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_O);
    study->setToolTip(
        tr("Review the results folder accelcal-cli calibrate --out wrote: one row "
           "per recording, filtered to those that need a look (Ctrl+Shift+O)"));
    file->addSeparator();
    QAction* exportCsv = file->addAction(tr("&Export corrected recording…"), this,
                                         &MainWindow::exportCorrectedDialog);
    exportCsv->setShortcut(Qt::CTRL | Qt::Key_E);
    exportCsv->setToolTip(tr(
        "Write the recording with the calibration applied as CSV (or .csv.gz), in the background"));
    QAction* exportPng =
        file->addAction(tr("Export &report (PNG)…"), this, &MainWindow::exportReportDialog);
    exportPng->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_E);
    exportPng->setToolTip(
        tr("A one-page image of the recording, the fit, the sphere and the verdict"));
    file->addAction(tr("Save &coefficients…"), this, &MainWindow::saveCoefficientsDialog);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* calibration = menuBar()->addMenu(tr("&Calibration"));
    QAction* calibrate = calibration->addAction(tr("&Calibrate"), session_, &Session::calibrate);
    calibrate->setShortcuts({QKeySequence(Qt::Key_F5), QKeySequence(Qt::CTRL | Qt::Key_R)});
    calibrate->setToolTip(tr("Fit the chosen method on the still windows selected now (F5)"));
    calibration->addAction(tr("C&ompare methods"), session_, &Session::compareMethods)
        ->setShortcut(Qt::SHIFT | Qt::Key_F5);
    calibration->addSeparator();
    calibration->addAction(tr("&Load coefficients…"), this, &MainWindow::loadCoefficientsDialog)
        ->setShortcut(Qt::CTRL | Qt::Key_L);
    calibration
        ->addAction(tr("Load coefficients of this &device…"), this,
                    &MainWindow::loadDeviceCoefficientsDialog)
        ->setToolTip(tr("From a folder of results: the accepted one of this recording's serial "
                        "nearest in time, judged on this recording"));
    calibration->addAction(tr("&Save coefficients…"), this, &MainWindow::saveCoefficientsDialog)
        ->setShortcut(QKeySequence::Save);
    saveToStudy_ =
        calibration->addAction(tr("Save into s&tudy…"), this, &MainWindow::saveToStudyDialog);
    saveToStudy_->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
    saveToStudy_->setToolTip(
        tr("Write this calibration into the study it was opened from, in "
           "place of its result (the earlier one kept, with your reason)"));
    saveToStudy_->setEnabled(false);
    calibration->addAction(tr("&Forget loaded coefficients"), session_,
                           &Session::clearFileCoefficients);
    calibration->addSeparator();
    // Stretches excluded by hand (Ctrl+drag on a time plot), and the list the command
    // line takes as --exclude.
    calibration->addAction(tr("Save e&xclusions…"), this, &MainWindow::saveExclusionsDialog)
        ->setToolTip(
            tr("Write the excluded stretches as the list accelcal-cli calibrate --exclude reads"));
    calibration->addAction(tr("Load exclusio&ns…"), this, &MainWindow::loadExclusionsDialog);
    calibration->addAction(tr("Clear exclusions"), session_,
                           [this] { session_->setExclusions({}); });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* reset = view->addAction(tr("&Whole recording"), range_, &ViewRange::reset);
    reset->setShortcuts({QKeySequence(Qt::Key_Home), QKeySequence(Qt::CTRL | Qt::Key_0)});
    QAction* zoomIn = view->addAction(tr("Zoom &in"), this, [this] {
        range_->zoomAround((range_->startS() + range_->endS()) / 2, 0.5);
    });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction* zoomOut = view->addAction(tr("Zoom &out"), this, [this] {
        range_->zoomAround((range_->startS() + range_->endS()) / 2, 2);
    });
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
        QMessageBox::about(
            this, tr("About accelcal"),
            tr("<b>accelcal %1</b><p>Auto-calibration of accelerometer recordings (van Hees et al. "
               "2014).</p>")
                .arg(ACCELCAL_VERSION));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("main");
    bar->addAction(open);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Threshold ")));
    threshold_ = numberBox("threshold", 0.5);
    threshold_->setToolTip(tr("Stillness threshold: a window is still when the SD of each axis is "
                              "below this (van Hees: "
                              "13 mg). Also set by dragging the red line.") +
                           rangeTip("threshold"));
    connect(threshold_, &QDoubleSpinBox::valueChanged, session_, &Session::setThresholdMg);
    bar->addWidget(threshold_);
    bar->addWidget(new QLabel(tr("  Window ")));
    window_ = numberBox("window", 1);
    window_->setToolTip(
        tr("Window length: the features are recomputed (in the background) when it changes.") +
        rangeTip("window"));
    connect(window_, &QDoubleSpinBox::valueChanged, session_, &Session::setWindowS);
    bar->addWidget(window_);
    bar->addWidget(new QLabel(tr("  Guard ")));
    guard_ = numberBox("guard", 0.5);
    guard_->setToolTip(tr("A still window also needs |mean| below this on every axis, to keep out "
                          "clipping (GGIR: 2 g).") +
                       rangeTip("guard"));
    connect(guard_, &QDoubleSpinBox::valueChanged, session_, &Session::setGuardG);
    bar->addWidget(guard_);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Method ")));
    method_ = new QComboBox;
    method_->addItem("robust", static_cast<int>(FitMethod::Robust));
    method_->addItem("converged", static_cast<int>(FitMethod::Converged));
    method_->addItem("ggir", static_cast<int>(FitMethod::Ggir));
    method_->setToolTip(tr(
        "robust: Ceres least squares with a Huber loss and standard errors (default); converged: "
        "GGIR's update run to convergence; ggir: GGIR exactly, early stop included"));
    connect(method_, &QComboBox::currentIndexChanged, this, [this](int i) {
        session_->setMethod(static_cast<FitMethod>(method_->itemData(i).toInt()));
    });
    bar->addWidget(method_);
    bar->addAction(calibrate);
    bar->addSeparator();
    bar->addAction(reset);
    bar->addAction(magnitude_);
}

void MainWindow::openDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open a recording"), lastFolder_,
                                     tr("Recordings (%1);;All files (*)").arg(recordingGlobs()));
    if (!path.isEmpty()) open(path);
}

void MainWindow::loadCoefficientsDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Load calibration coefficients"), lastFolder_,
        tr("Coefficients: accelcal or actipy JSON, GGIR CSV, omconvert or "
           "biobank options (*.json *.csv *.txt);;All files (*)"));
    if (!path.isEmpty() && session_->loadCoefficients(path))
        status_->setText(tr("Coefficients loaded from %1").arg(path));
}

void MainWindow::loadDeviceCoefficientsDialog() {
    if (!session_->hasRecording()) return;
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("A folder of accelcal results of this device"), lastFolder_);
    if (!folder.isEmpty() && session_->loadCoefficients(folder))
        status_->setText(
            tr("Coefficients of this device loaded from %1").arg(session_->givenSource()));
}

StudyWindow* MainWindow::studyWindow() {
    if (!study_) {
        study_ = new StudyWindow(this);
        connect(study_, &StudyWindow::openRequested, this, &MainWindow::openStudyRow);
        connect(study_, &StudyWindow::problem, this, &MainWindow::showError);
        connect(study_, &StudyWindow::tablesRebuilt, this, [this](bool ok, const QString& error) {
            if (!ok) showError(study_->folder(), error);
        });
        connect(study_, &StudyWindow::loaded, this, [this](bool ok, const QString& error) {
            if (ok)
                QSettings().setValue("lastStudy", study_->folder());
            else
                showError(study_->folder(), error);
        });
    }
    return study_;
}

void MainWindow::openStudy(const QString& folder) {
    StudyWindow* w = studyWindow();
    w->show();
    w->raise();
    w->openFolder(folder);
}

void MainWindow::openStudyDialog() {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Open a study: the folder accelcal-cli calibrate --out wrote"),
        QSettings().value("lastStudy", lastFolder_).toString());
    if (!folder.isEmpty()) openStudy(folder);
}

void MainWindow::openStudyRow(const QString& path, const QString& resultPath,
                              const PipelineOptions& made) {
    if (session_->busy()) {
        showError(path, tr("another file is still being read"));
        return;
    }
    lastFolder_ = QFileInfo(path).absolutePath();
    pendingStudyRow_ = {path, resultPath};
    session_->openAsCalibrated(path, made);
    raise();
    activateWindow();
}

bool MainWindow::saveToStudy(const QString& reason) {
    const QString result = studyResult_;
    const auto refuse = [&](const QString& why) {
        showError(result.isEmpty() ? session_->path() : result, why);
        return false;
    };
    if (result.isEmpty() || !session_->hasRecording())
        return refuse(tr("This recording was not opened from a study (File > Open study)."));
    if (session_->busy()) return refuse(tr("Wait until the work running has finished."));
    if (session_->resultStale())
        return refuse(
            tr("The settings changed since the calibration: calibrate again (F5) "
               "before saving it into the study."));
    if (session_->effective().findings.empty() ||
        session_->effective().findings.front().code == finding::kNotFittedYet)
        return refuse(
            tr("Nothing to save yet: calibrate (F5), load coefficients or reject "
               "first."));
    try {
        ResultWriteOptions write;  // personal header fields left out, as in the batch
        write.input = session_->recording()->identity;
        replaceStudyResult(result.toStdString(), resultToJson(session_->snapshot(), write),
                           reason.toStdString());
    } catch (const std::exception& e) {
        return refuse(QString::fromUtf8(e.what()));
    }
    status_->setText(tr("Saved into the study as %1 (the earlier result, its corrected file "
                        "and report are in its history; rebuild the study's tables in the "
                        "study window)")
                         .arg(QFileInfo(result).fileName()));
    if (study_) study_->reloadResult(result);
    return true;
}

void MainWindow::saveToStudyDialog() {
    bool ok = false;
    const QString reason = QInputDialog::getText(
        this, tr("Save into the study"),
        tr("Why is this result changed? (kept with it and in the study's history)"),
        QLineEdit::Normal, QString(), &ok);
    if (ok) saveToStudy(reason);
}

void MainWindow::saveCoefficientsDialog() {
    if (!session_->hasRecording()) return;
    const QString base = QFileInfo(session_->path()).fileName();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save calibration coefficients"),
        QDir(lastFolder_).filePath(base + ".calibration.json"),
        tr("accelcal JSON (*.json);;GGIR backup.cal.coef CSV (*.csv)"));
    if (!path.isEmpty()) saveCoefficients(path);
}

bool MainWindow::saveCoefficients(const QString& path) {
    try {
        const FileCalibration f = session_->snapshot();
        const std::string file = path.toStdString();
        if (path.endsWith(".json", Qt::CaseInsensitive)) {
            ResultWriteOptions write;  // personal header fields left out, as in the batch
            if (session_->recording()) write.input = session_->recording()->identity;
            writeFileAtomically(file, resultToJson(f, write));
        } else {
            const std::string recording = QFileInfo(session_->path()).fileName().toStdString();
            CoefficientRecord record = recordOf(f.result, recording, f.still.completeHours());
            record.serial = f.info.serial;
            writeFileAtomically(file, ggirCsvHeader() + ggirCsvRow(record));
            // The row is written (accelcal reads a file's only row whatever its name), but
            // GGIR matches rows by file name and would not find this one.
            if (const std::string why = ggirUnmatchableName(recording); !why.empty())
                QMessageBox::warning(
                    this, tr("GGIR will not match this row"),
                    tr("%1 was written, but GGIR will not apply it to %2: %3. Rename the "
                       "recording to give GGIR its coefficients.")
                        .arg(path, QString::fromStdString(recording), QString::fromStdString(why)));
        }
        status_->setText(tr("Coefficients written to %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        showError(path, QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::exportCorrectedDialog() {
    if (!session_->hasRecording() || session_->busy()) return;
    const bool applied = !session_->applied().isIdentity();
    if (!applied &&
        QMessageBox::question(
            this, tr("No calibration applied"),
            tr("No accepted calibration is applied: the exported values would be those of the "
               "file. Export the recording unchanged?")) != QMessageBox::Yes)
        return;
    const QString base = QFileInfo(session_->path()).fileName();
    // The dialog asks before replacing a file.
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export the corrected recording"),
                                     QDir(lastFolder_).filePath(base + ".corrected.csv"),
                                     tr("CSV (*.csv);;Compressed CSV (*.csv.gz);;"
                                        "NumPy structured array (*.npy);;"
                                        "HDF5, a dataset per column (*.h5 *.hdf5)"));
    if (!path.isEmpty()) exportCorrected(path);
}

void MainWindow::exportCorrected(const QString& path) {
    session_->exportCorrected(path, session_->applied());
}

void MainWindow::saveExclusionsDialog() {
    if (!session_->hasRecording()) return;
    const QString base = QFileInfo(session_->path()).fileName();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save the excluded stretches"),
        QDir(lastFolder_).filePath(base + ".exclusions.csv"), tr("Exclusion lists (*.csv *.txt)"));
    if (!path.isEmpty()) saveExclusions(path);
}

bool MainWindow::saveExclusions(const QString& path) {
    try {
        writeFileAtomically(path.toStdString(), exclusionsText(session_->exclusions()));
        status_->setText(
            tr("%1 excluded stretches written to %2").arg(session_->exclusions().size()).arg(path));
        return true;
    } catch (const std::exception& e) {
        showError(path, QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::loadExclusionsDialog() {
    if (!session_->hasRecording()) return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load excluded stretches"), lastFolder_,
                                     tr("Exclusion lists (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty()) loadExclusions(path);
}

bool MainWindow::loadExclusions(const QString& path) {
    try {
        session_->setExclusions(readExclusions(path.toStdString()));
        status_->setText(
            tr("%1 excluded stretches from %2").arg(session_->exclusions().size()).arg(path));
        return true;
    } catch (const std::exception& e) {
        showError(path, QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::exportReportDialog() {
    if (!session_->hasRecording() || session_->busy()) return;
    bool refit = false;
    if (session_->resultStale()) {
        QMessageBox box(QMessageBox::Question, tr("The calibration is stale"),
                        tr("The calibration shown was made with other settings than those shown "
                           "now (the threshold, "
                           "window, guard or method changed). A report shows one state: calibrate "
                           "with the settings "
                           "shown now, then write it?"),
                        QMessageBox::Cancel, this);
        QPushButton* calibrate =
            box.addButton(tr("Calibrate, then export"), QMessageBox::AcceptRole);
        box.exec();
        if (box.clickedButton() != calibrate) return;
        refit = true;
    }
    const QString base = QFileInfo(session_->path()).fileName();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the report"), QDir(lastFolder_).filePath(base + ".report.png"),
        tr("PNG (*.png)"));
    if (path.isEmpty()) return;
    if (refit)
        calibrateThenExportReport(path);
    else
        exportReport(path);
}

void MainWindow::calibrateThenExportReport(const QString& path) {
    // Once the fit is done (or cancelled: then nothing is written, and the panel says why).
    auto* once = new QObject(this);
    connect(session_, &Session::busyChanged, once, [this, once, path](bool busy) {
        if (busy) return;
        once->deleteLater();
        // The session takes the result in just after it says it is no longer busy.
        QTimer::singleShot(0, this, [this, path] {
            if (session_->result() && !session_->resultStale())
                exportReport(path);
            else
                status_->setText(tr("The report was not written: the calibration did not finish."));
        });
    });
    session_->calibrate();
}

bool MainWindow::exportReport(const QString& path) {
    if (session_->resultStale()) {
        showError(path, tr("the report was not written: the calibration shown was made with other "
                           "settings than those "
                           "shown now (the threshold, window, guard or method changed). Calibrate "
                           "again (F5), then "
                           "export the report."));
        return false;
    }
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        writeReportPng(session_->snapshot(), path.toStdString());
        QGuiApplication::restoreOverrideCursor();
        status_->setText(tr("Report written to %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        QGuiApplication::restoreOverrideCursor();
        showError(path, QString::fromUtf8(e.what()));
        return false;
    }
}

namespace {
// A plain CSV (or a text export) by its name: the files the import choices apply to.
bool textFile(const QString& path) {
    const QString p = path.toLower();
    return p.endsWith(".csv") || p.endsWith(".csv.gz") || p.endsWith(".txt") ||
           p.endsWith(".txt.gz");
}
}  // namespace

void MainWindow::open(const QString& path) {
    lastFolder_ = QFileInfo(path).absolutePath();
    // A CSV of a pattern read before with chosen options is read so again.
    const std::optional<ReadOptions> remembered =
        textFile(path) ? CsvImportDialog::remembered(path) : std::nullopt;
    session_->open(path, remembered.value_or(ReadOptions{}));
    if (remembered)
        status_->setText(tr("Reading %1 as other %2 files were read")
                             .arg(QFileInfo(path).fileName(), CsvImportDialog::patternOf(path)));
}

void MainWindow::openCsvWithOptions(const QString& path, const QString& problem) {
    CsvImportDialog dialog(path, CsvImportDialog::remembered(path).value_or(ReadOptions{}), problem,
                           this);
    if (dialog.exec() != QDialog::Accepted) return;
    CsvImportDialog::remember(path, dialog.options());
    lastFolder_ = QFileInfo(path).absolutePath();
    session_->open(path, dialog.options());
}

void MainWindow::openCsvDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open a CSV, choosing how to read it"), lastFolder_,
                                     tr("CSV (*.csv *.csv.gz *.txt);;All files (*)"));
    if (!path.isEmpty()) openCsvWithOptions(path, QString());
}

void MainWindow::recordingChanged() {
    const auto r = session_->recording();
    // Save into study belongs to the row this recording was opened from, if it was.
    studyResult_ = pendingStudyRow_.first == session_->path() ? pendingStudyRow_.second : QString();
    pendingStudyRow_ = {};
    saveToStudy_->setEnabled(!studyResult_.isEmpty());
    {
        const QSignalBlocker blockWindow(window_), blockGuard(guard_), blockMethod(method_);
        window_->setValue(session_->featureOptions().windowS);
        guard_->setValue(session_->stillness().meanGuardG);
        method_->setCurrentIndex(std::max(
            0, method_->findData(static_cast<int>(session_->calibrationOptions().method))));
    }
    const Timeline& tl = session_->features().timeline;
    // The whole recording to the end of its last window, so the time ticks fall evenly.
    const double windowS = session_->features().windowS;
    range_->setFull(tl.firstS, tl.firstS + std::ceil((tl.lastS - tl.firstS) / windowS) * windowS);
    addRecent(session_->path());
    setWindowTitle(tr("%1 – accelcal").arg(QFileInfo(session_->path()).fileName()));
    status_->setText(tr("%1: %2 samples, %3 windows")
                         .arg(QFileInfo(session_->path()).fileName())
                         .arg(tl.samples)
                         .arg(session_->features().windows.size()));
}

void MainWindow::showError(const QString& path, const QString& message) {
    if (errorBox_) errorBox_->close();
    errorBox_ =
        new QMessageBox(QMessageBox::Warning, tr("Problem with %1").arg(QFileInfo(path).fileName()),
                        message, QMessageBox::Ok, this);
    errorBox_->setInformativeText(
        session_->hasRecording() ? tr("The recording shown before is still open.") : QString());
    errorBox_->setAttribute(Qt::WA_DeleteOnClose);
    // A CSV the automatic reading got wrong: choose its columns, units, rate, delimiter.
    if (textFile(path) && !session_->busy()) {
        QPushButton* choose =
            errorBox_->addButton(tr("Choose how to read it…"), QMessageBox::ActionRole);
        connect(choose, &QPushButton::clicked, this, [this, path, message] {
            QTimer::singleShot(0, this,
                               [this, path, message] { openCsvWithOptions(path, message); });
        });
    }
    errorBox_->open();  // window-modal, does not block the event loop
}

void MainWindow::addRecent(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(absolute);
    recent_.prepend(absolute);
    while (recent_.size() > kRecentFiles)
        recent_.removeLast();
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& path : recent_)
        recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { open(path); })
            ->setToolTip(path);
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::restoreSettings() {
    QSettings s;
    if (!restoreGeometry(s.value("window/geometry").toByteArray())) {
        // The first start: 1400 x 900, or the screen's room when it has less (a laptop).
        const QRect room = screen() ? screen()->availableGeometry() : QRect(0, 0, 1400, 900);
        resize(std::min(1400, room.width()), std::min(900, room.height()));
    }
    restoreState(s.value("window/state").toByteArray());
    lastFolder_ = s.value("lastFolder").toString();
    recent_ = s.value("recentFiles").toStringList();
    rebuildRecentMenu();
    threshold_->setValue(
        s.value("thresholdMg", numberOption("threshold").defaultValue()).toDouble());
    window_->setValue(s.value("windowS", numberOption("window").defaultValue()).toDouble());
    guard_->setValue(s.value("guardG", numberOption("guard").defaultValue()).toDouble());
    magnitude_->setChecked(s.value("showMagnitude", false).toBool());
    method_->setCurrentIndex(
        std::max(0, method_->findText(s.value("method", "robust").toString())));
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
    s.setValue("method", method_->currentText());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    session_->cancel();
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
        event->mimeData()->urls().first().isLocalFile())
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
