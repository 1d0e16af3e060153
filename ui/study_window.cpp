// SPDX-License-Identifier: GPL-3.0-or-later
#include "study_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QTableView>
#include <QVBoxLayout>

#include <filesystem>
#include <utility>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/still_point_tables.h"
#include "accelcal/study.h"
#include "accelcal/study_folder.h"
#include "device_plot.h"
#include "sphere_glyph.h"
#include "study_filter.h"
#include "study_model.h"
#include "study_overview.h"

namespace accelcal::ui {

StudyWindow::StudyWindow(QWidget* parent)
    : QWidget(parent, Qt::Window),
      model_(new StudyModel(this)),
      filter_(new StudyFilter(this)),
      table_(new QTableView),
      show_(new QComboBox),
      uncertainty_(new QDoubleSpinBox),
      serial_(new QComboBox),
      name_(new QLineEdit),
      count_(new QLabel),
      progress_(new QProgressBar),
      cancel_(new QPushButton(tr("Cancel"))),
      tablesNote_(new QLabel),
      rebuild_(new QPushButton(tr("Rebuild tables"))),
      acceptedOnly_(new QCheckBox(tr("GGIR rows for accepted calibrations only"))),
      device_(new QPushButton(tr("Device's coefficients…"))),
      pool_(new QPushButton(tr("Pool the device's recordings…"))),
      overview_(new QPushButton(tr("Overview (PNG)…"))) {
    setWindowTitle(tr("Study – accelcal"));
    filter_->setSourceModel(model_);

    show_->addItem(tr("All recordings"), static_cast<int>(StudyFilter::Show::All));
    show_->addItem(tr("Accepted"), static_cast<int>(StudyFilter::Show::Accepted));
    show_->addItem(tr("Refused or not calibrated"),
                   static_cast<int>(StudyFilter::Show::NeedsALook));
    show_->setToolTip(
        tr("Which calibrations to list: those a person should look at are the "
           "refused ones and those the gates stopped"));
    connect(show_, &QComboBox::currentIndexChanged, this, [this](int i) {
        filter_->setShow(static_cast<StudyFilter::Show>(show_->itemData(i).toInt()));
        updateCount();
    });
    uncertainty_->setRange(0, 1000);
    uncertainty_->setDecimals(1);
    uncertainty_->setSuffix(tr(" mg"));
    uncertainty_->setSpecialValueText(tr("any"));
    uncertainty_->setToolTip(
        tr("Only calibrations whose uncertainty is above this (mg): how far "
           "the calibrated values could be off through the fit itself"));
    connect(uncertainty_, &QDoubleSpinBox::valueChanged, this, [this](double mg) {
        filter_->setUncertaintyAboveMg(mg);
        updateCount();
    });
    serial_->setToolTip(tr("One device's recordings only"));
    serial_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    connect(serial_, &QComboBox::currentIndexChanged, this, [this](int i) {
        filter_->setSerial(i <= 0 ? QString() : serial_->itemText(i));
        updateCount();
    });
    name_->setPlaceholderText(tr("File name contains… (Ctrl+F)"));
    name_->setClearButtonEnabled(true);
    connect(name_, &QLineEdit::textChanged, this, [this](const QString& text) {
        filter_->setNameContains(text);
        updateCount();
    });
    auto* find = new QShortcut(QKeySequence::Find, this);
    connect(find, &QShortcut::activated, name_, [this] { name_->setFocus(); });

    auto* filters = new QHBoxLayout;
    filters->addWidget(new QLabel(tr("Show")));
    filters->addWidget(show_);
    filters->addWidget(new QLabel(tr("Uncertainty above")));
    filters->addWidget(uncertainty_);
    filters->addWidget(new QLabel(tr("Serial")));
    filters->addWidget(serial_);
    filters->addWidget(name_, 1);
    device_->setToolTip(
        tr("The offset and gain of every recording of the selected row's device "
           "against time: a drifting or damaged device shows"));
    device_->setEnabled(false);
    connect(device_, &QPushButton::clicked, this, [this] {
        const QModelIndex at = table_->currentIndex();
        if (at.isValid())
            showDevice(filter_->index(at.row(), StudyModel::Serial).data().toString());
    });
    pool_->setToolTip(
        tr("Open the selected row's recording to fit it with the still windows of its "
           "device's other recordings in this study (their still-point tables; those "
           "missing are made from the recordings and kept): a device calibrated from "
           "several recordings, none of which covers the sphere alone"));
    pool_->setEnabled(false);
    connect(pool_, &QPushButton::clicked, this, [this] {
        if (table_->currentIndex().isValid()) openPooled(table_->currentIndex().row());
    });

    table_->setModel(filter_);
    table_->setItemDelegateForColumn(StudyModel::Sphere, new SphereGlyphDelegate(table_));
    table_->setSortingEnabled(true);
    table_->sortByColumn(StudyModel::Recording, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    // Fixed heights and widths: nothing is measured per row, so 10,000 rows scroll freely.
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    table_->horizontalHeader()->setStretchLastSection(true);
    // In the columns' order (study_model.h), wide enough for their headers and figures.
    const int widths[StudyModel::ColumnCount] = {170, 100, 120, 85,  80, 115, 65,
                                                 110, 90,  165, 130, 70, 150};
    for (int c = 0; c < StudyModel::ColumnCount; ++c)
        table_->setColumnWidth(c, widths[c]);
    table_->setToolTip(tr("Double-click or Enter opens the recording as it was calibrated"));
    connect(table_, &QTableView::activated, this,
            [this](const QModelIndex& index) { openRow(index.row()); });
    connect(table_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& at) {
                const bool serial =
                    at.isValid() &&
                    !filter_->index(at.row(), StudyModel::Serial).data().toString().isEmpty();
                device_->setEnabled(serial);
                pool_->setEnabled(serial);
            });

    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(260);
    progress_->hide();
    cancel_->hide();
    cancel_->setShortcut(Qt::Key_Escape);
    connect(cancel_, &QPushButton::clicked, &task_, &BackgroundTask::cancel);
    connect(&task_, &BackgroundTask::progressed, this,
            [this](double fraction, const QString& step) {
                progress_->setValue(static_cast<int>(fraction * 1000));
                progress_->setFormat(step + " %p%");
            });
    connect(&task_, &BackgroundTask::finished, this, &StudyWindow::finishTask);
    // The tables a study hands on (GGIR's CSV above all) must say what its results say.
    tablesNote_->setWordWrap(true);
    tablesNote_->setStyleSheet("color: #b05000");
    rebuild_->setToolTip(
        tr("Write accelcal-summary.csv, accelcal-ggir-coefficients.csv and "
           "accelcal-biobank-files.csv again from every result, as "
           "accelcal-cli summarize does"));
    acceptedOnly_->setToolTip(
        tr("Leave refused calibrations out of the GGIR CSV, so that GGIR "
           "fits those recordings itself (summarize's "
           "--ggir-csv-accepted-only)"));
    connect(rebuild_, &QPushButton::clicked, this, &StudyWindow::rebuildTables);
    auto* tables = new QHBoxLayout;
    tables->addWidget(tablesNote_, 1);
    tables->addWidget(acceptedOnly_);
    tables->addWidget(rebuild_);
    showTables({});
    auto* bottom = new QHBoxLayout;
    overview_->setToolTip(
        tr("The study on one page (PNG): verdicts, the error before and after, "
           "the devices whose offsets moved most"));
    connect(overview_, &QPushButton::clicked, this, &StudyWindow::exportOverviewDialog);
    bottom->addWidget(count_, 1);
    bottom->addWidget(device_);
    bottom->addWidget(pool_);
    bottom->addWidget(overview_);
    bottom->addWidget(progress_);
    bottom->addWidget(cancel_);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(filters);
    layout->addWidget(table_, 1);
    layout->addLayout(tables);
    layout->addLayout(bottom);
    resize(1200, 640);  // within a 1366 x 768 screen
    const QSettings settings;
    table_->horizontalHeader()->restoreState(settings.value("study/header").toByteArray());
    updateCount();
}

StudyWindow::~StudyWindow() {
    QSettings().setValue("study/header", table_->horizontalHeader()->saveState());
    task_.stop();
}

void StudyWindow::openFolder(const QString& folder) {
    if (task_.running()) return;
    showTables({});
    pendingFolder_ = QDir(folder).absolutePath();
    const std::string path = pendingFolder_.toStdString();
    job_ = Job::Load;
    task_.start([path](const Progress& progress) {
        Study study = readStudy(path, progress);
        const TablesNow tables = tablesNow(study, tablesBehindResults(path, TableOptions{}));
        return std::any(std::pair(std::move(study), tables));
    });
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    count_->setText(tr("Reading the results in %1…").arg(folder));
}

void StudyWindow::finishTask(bool ok, bool cancelled, const QString& error) {
    progress_->hide();
    cancel_->hide();
    const Job job = std::exchange(job_, Job::None);
    std::any made = task_.takeResult();
    if (job == Job::Pool) {
        updateCount();
        if (!ok) {
            if (!cancelled) emit problem(pendingPoolRow_.first, error);
            return;
        }
        auto [tables, unread] =
            std::any_cast<std::pair<std::vector<std::string>, std::vector<std::string>>>(
                std::move(made));
        if (!unread.empty())
            count_->setText(
                tr("Not pooled, could not be read: %1")
                    .arg(QString::fromStdString(unread.front())) +
                (unread.size() > 1 ? tr(" (and %1 more)").arg(unread.size() - 1) : QString()));
        if (tables.empty()) {
            emit problem(pendingPoolRow_.first,
                         tr("None of this device's other recordings could be read: %1")
                             .arg(QString::fromStdString(unread.front())));
            return;
        }
        PipelineOptions pooled = pendingPool_;
        pooled.poolTables = std::move(tables);
        emit openRequested(pendingPoolRow_.first, pendingPoolRow_.second, pooled);
        return;
    }
    if (job == Job::Tables) {
        rebuild_->setEnabled(true);
        if (ok) {
            const auto tables = std::any_cast<StudyTables>(made);
            showTables({});
            count_->setText(tr("The study's tables were written again: %1 rows").arg(tables.rows));
        } else {
            updateCount();
        }
        if (!cancelled) emit tablesRebuilt(ok, error);
        return;
    }
    if (!ok) {
        updateCount();
        if (!cancelled) emit loaded(false, error);
        return;
    }
    auto [study, tables] = std::any_cast<std::pair<Study, TablesNow>>(std::move(made));
    folder_ = pendingFolder_;
    setWindowTitle(tr("Study %1 – accelcal").arg(QDir(folder_).dirName()));
    model_->setStudy(std::move(study));
    const QSignalBlocker block(serial_);
    serial_->clear();
    serial_->addItem(tr("All"));
    serial_->addItems(model_->serials());
    filter_->setSerial({});
    updateCount();
    showTables(tables);
    emit loaded(true, {});
}

// From the results read already: only the tables' times and the GGIR CSV are read here.
StudyWindow::TablesNow StudyWindow::tablesNow(const Study& study, bool behind) {
    std::vector<FileOutcome> results;
    results.reserve(study.entries.size());
    for (const StudyEntry& e : study.entries) {
        FileOutcome& o = results.emplace_back();
        o.input = e.recordingPath();
        o.record = e.record;
        o.resultPath = e.resultPath;
    }
    return {behind, behind && ggirCsvAcceptedOnly(study.folder, TableOptions{}, results)};
}

void StudyWindow::showTables(const TablesNow& tables) {
    tablesNote_->setText(
        tables.behind
            ? tr("The study's tables (accelcal-summary.csv, accelcal-ggir-coefficients.csv) "
                 "do not hold its latest results: rebuild them before handing them on.")
            : QString());
    // As the GGIR CSV was written (a run's --ggir-csv-accepted-only), unless changed here.
    acceptedOnly_->setChecked(tables.acceptedOnly);
    for (QWidget* w : {static_cast<QWidget*>(tablesNote_), static_cast<QWidget*>(rebuild_),
                       static_cast<QWidget*>(acceptedOnly_)})
        w->setVisible(tables.behind);
}

void StudyWindow::rebuildTables() {
    if (task_.running() || folder_.isEmpty()) return;
    TableOptions options;
    options.ggirAcceptedOnly = acceptedOnly_->isChecked();
    job_ = Job::Tables;
    rebuild_->setEnabled(false);
    task_.start([folder = folder_.toStdString(), options](const Progress&) {
        return std::any(writeStudyTables(folder, {}, options));
    });
    count_->setText(tr("Writing the study's tables…"));
}

void StudyWindow::updateCount() {
    const int all = model_->rowCount();
    QString text = tr("%1 of %2 recordings").arg(filter_->rowCount()).arg(all);
    if (const auto bad = model_->study().unreadable.size())
        text += bad == 1 ? tr("; 1 result file could not be read")
                         : tr("; %1 result files could not be read").arg(bad);
    count_->setText(text);
    if (const auto bad = model_->study().unreadable.size())
        count_->setToolTip(QString::fromStdString(model_->study().unreadable.front()) +
                           (bad > 1 ? tr("\n… and %1 more").arg(bad - 1) : QString()));
}

void StudyWindow::openRow(int viewRow) {
    const QModelIndex index = filter_->index(viewRow, 0);
    if (!index.isValid()) return;
    const StudyEntry& e = model_->entry(filter_->mapToSource(index).row());
    if (!refuseUnreadableOptions(e))
        emit openRequested(QString::fromStdString(e.recordingPath()),
                           QString::fromStdString(e.resultPath), e.options);
}

DevicePlot* StudyWindow::devicePlot() const {
    return devicePlot_;
}

DevicePlot* StudyWindow::showDevice(const QString& serial) {
    if (devicePlot_) devicePlot_->close();
    devicePlot_ = new DevicePlot(model_->study(), serial.toStdString(), this);
    devicePlot_->setAttribute(Qt::WA_DeleteOnClose);
    devicePlot_->show();
    return devicePlot_;
}

// A result whose options this version cannot read back is never opened with others.
bool StudyWindow::refuseUnreadableOptions(const StudyEntry& e) {
    if (e.optionsProblem.empty()) return false;
    emit problem(QString::fromStdString(e.resultPath),
                 tr("Its options cannot be read back (%1), so its recording cannot be opened "
                    "as it was calibrated; open the recording with File > Open.")
                     .arg(QString::fromStdString(e.optionsProblem)));
    return true;
}

void StudyWindow::openPooled(int viewRow) {
    const QModelIndex index = filter_->index(viewRow, 0);
    if (!index.isValid() || task_.running()) return;
    const StudyEntry& e = model_->entry(filter_->mapToSource(index).row());
    if (refuseUnreadableOptions(e)) return;
    // The device's other recordings: their still-point tables in the study, as
    // --still-points wrote them, else made now from the recording with its result's options.
    struct Missing {
        std::string recording, table;
        PipelineOptions options;
    };
    std::vector<std::string> tables;
    std::vector<Missing> missing;
    std::error_code ec;
    for (const StudyEntry& other : model_->study().entries) {
        if (&other == &e || other.record.serial != e.record.serial || !other.optionsProblem.empty())
            continue;
        const std::string table =
            (std::filesystem::path(folder_.toStdString()) / stillPointsName(other.recordingPath()))
                .string();
        if (std::filesystem::is_regular_file(table, ec)) {
            tables.push_back(table);
        } else {
            PipelineOptions own = other.options;  // its own still windows, as its result took them
            own.coefficientsFile.clear();
            own.poolTables.clear();
            missing.push_back({other.recordingPath(), table, own});
        }
    }
    const QString recording = QString::fromStdString(e.recordingPath());
    if (tables.empty() && missing.empty()) {
        emit problem(recording, tr("No other recording of device %1 is in this study.")
                                    .arg(QString::fromStdString(e.record.serial)));
        return;
    }
    pendingPool_ = e.options;
    pendingPool_.poolTables.clear();
    pendingPool_.coefficientsFile.clear();  // pooling and given coefficients exclude each other
    pendingPoolRow_ = {recording, QString::fromStdString(e.resultPath)};
    job_ = Job::Pool;
    task_.start([tables, missing](const Progress& progress) {
        std::pair<std::vector<std::string>, std::vector<std::string>> made{tables, {}};
        for (std::size_t k = 0; k < missing.size(); ++k) {
            const Missing& m = missing[k];
            Progress part = progress;
            part.report = [&](double f, std::string_view) {
                progress.update(
                    (k + f) / missing.size(),
                    "still windows of " + std::filesystem::path(m.recording).filename().string());
            };
            try {
                writeFileAtomically(
                    m.table, stillPointTableCsv(calibrateFile(m.recording, m.options, part)));
                made.first.push_back(m.table);
            } catch (const Cancelled&) {
                throw;
            } catch (const std::exception& e) {
                made.second.push_back(e.what());
            }
        }
        return std::any(made);
    });
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    count_->setText(
        tr("Reading the still windows of %1 recordings of this device…").arg(missing.size()));
}

bool StudyWindow::exportOverview(const QString& path) {
    try {
        writeStudyOverviewPng(model_->study(), path.toStdString());
    } catch (const std::exception& e) {
        emit problem(path, QString::fromUtf8(e.what()));
        return false;
    }
    count_->setText(tr("The study's overview was written to %1").arg(path));
    return true;
}

void StudyWindow::exportOverviewDialog() {
    if (folder_.isEmpty()) return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Write the study's overview"),
        QDir(folder_).filePath("accelcal-study-overview.png"), tr("PNG image (*.png)"));
    if (!path.isEmpty()) exportOverview(path);
}

void StudyWindow::reloadResult(const QString& resultPath) {
    try {
        model_->updateEntry(readStudyEntry(resultPath.toStdString()));
    } catch (const Error& e) {
        emit loaded(false, QString::fromUtf8(e.what()));
    }
    updateCount();
    showTables(tablesNow(model_->study(), true));  // a result was just written after them
}

}  // namespace accelcal::ui
