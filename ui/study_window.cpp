// SPDX-License-Identifier: GPL-3.0-or-later
#include "study_window.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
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

#include "accelcal/error.h"
#include "accelcal/study.h"
#include "sphere_glyph.h"
#include "study_filter.h"
#include "study_model.h"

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
      cancel_(new QPushButton(tr("Cancel"))) {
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
    const int widths[StudyModel::ColumnCount] = {100, 130, 70,  70, 80,  60, 110,
                                                 110, 150, 150, 70, 120, 200};
    for (int c = 0; c < StudyModel::ColumnCount; ++c)
        table_->setColumnWidth(c, widths[c]);
    table_->setToolTip(tr("Double-click or Enter opens the recording as it was calibrated"));
    connect(table_, &QTableView::activated, this,
            [this](const QModelIndex& index) { openRow(index.row()); });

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
    connect(&task_, &BackgroundTask::finished, this, &StudyWindow::finishLoading);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(count_, 1);
    bottom->addWidget(progress_);
    bottom->addWidget(cancel_);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(filters);
    layout->addWidget(table_, 1);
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
    pendingFolder_ = folder;
    const std::string path = QDir(folder).absolutePath().toStdString();
    task_.start([path](const Progress& progress) { return std::any(readStudy(path, progress)); });
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    count_->setText(tr("Reading the results in %1…").arg(folder));
}

void StudyWindow::finishLoading(bool ok, bool cancelled, const QString& error) {
    progress_->hide();
    cancel_->hide();
    std::any made = task_.takeResult();
    if (!ok) {
        updateCount();
        if (!cancelled) emit loaded(false, error);
        return;
    }
    folder_ = pendingFolder_;
    setWindowTitle(tr("Study %1 – accelcal").arg(QDir(folder_).dirName()));
    model_->setStudy(std::any_cast<Study>(std::move(made)));
    const QSignalBlocker block(serial_);
    serial_->clear();
    serial_->addItem(tr("All serials"));
    serial_->addItems(model_->serials());
    filter_->setSerial({});
    updateCount();
    emit loaded(true, {});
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
    emit openRequested(QString::fromStdString(e.recordingPath()),
                       QString::fromStdString(e.resultPath), e.options);
}

void StudyWindow::reloadResult(const QString& resultPath) {
    try {
        model_->updateEntry(readStudyEntry(resultPath.toStdString()));
    } catch (const Error& e) {
        emit loaded(false, QString::fromUtf8(e.what()));
    }
    updateCount();
}

}  // namespace accelcal::ui
