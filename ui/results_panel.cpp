// SPDX-License-Identifier: GPL-3.0-or-later
#include "results_panel.h"

#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "coefficient_text.h"
#include "session.h"

namespace accelcal::ui {

namespace {
QString number(double v, int decimals) {
    return decimalText(v, decimals);
}
const char* kAxes[3] = {"x", "y", "z"};
}  // namespace

ResultsPanel::ResultsPanel(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    auto* buttons = new QGridLayout;
    auto* calibrate = new QPushButton(tr("Calibrate"));
    calibrate->setToolTip(tr("Fit with the chosen method on the still windows now selected (F5)"));
    auto* compare = new QPushButton(tr("Compare methods"));
    compare->setToolTip(
        tr("Fit ggir, converged and robust on the same still windows and show them side by side"));
    reject_ = new QPushButton(tr("Reject"));
    reject_->setCheckable(true);
    reject_->setToolTip(
        tr("Do not apply this calibration even though the QC accepts it (identity is applied)"));
    auto* load = new QPushButton(tr("Load coefficients…"));
    load->setToolTip(
        tr("Apply the coefficients of another recording of the same device (accelcal JSON or GGIR "
           "CSV)"));
    auto* save = new QPushButton(tr("Save coefficients…"));
    save->setToolTip(
        tr("Write the coefficients as accelcal JSON (.json) or as the CSV GGIR takes as "
           "backup.cal.coef (.csv)"));
    buttons->addWidget(calibrate, 0, 0);
    buttons->addWidget(compare, 0, 1);
    buttons->addWidget(reject_, 0, 2);
    buttons->addWidget(load, 1, 0);
    buttons->addWidget(save, 1, 1);
    layout->addLayout(buttons);
    connect(calibrate, &QPushButton::clicked, this, &ResultsPanel::calibrateRequested);
    connect(compare, &QPushButton::clicked, this, &ResultsPanel::compareRequested);
    connect(load, &QPushButton::clicked, this, &ResultsPanel::loadRequested);
    connect(save, &QPushButton::clicked, this, &ResultsPanel::saveRequested);
    connect(reject_, &QPushButton::toggled, session_, &Session::rejectCalibration);

    status_ = new QLabel;
    status_->setWordWrap(true);
    layout->addWidget(status_);
    // The verdict first: what is applied, and why, above the fold.
    verdict_ = new QLabel;
    verdict_->setWordWrap(true);
    verdict_->setTextFormat(Qt::RichText);
    layout->addWidget(verdict_);
    table_ = new QTableWidget(4, 3);
    table_->setHorizontalHeaderLabels({"x", "y", "z"});
    QStringList rowNames;
    for (int row = 0; row < kCoefficientRows; ++row)
        rowNames << coefficientRowName(CoefficientRow(row));
    table_->setVerticalHeaderLabels(rowNames);
    table_->verticalHeaderItem(0)->setToolTip(
        tr("cal = (raw + offset) × scale + (T − Tref) × slope (GGIR's form)"));
    table_->verticalHeaderItem(3)->setToolTip(
        tr("The same model as cal = intercept + scale × raw + slope × T (actipy's form)"));
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setMinimumHeight(4 * 26 + 30);
    table_->setMaximumHeight(4 * 30 + 34);
    layout->addWidget(table_);
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(summary_);
    comparison_ = new QTableWidget(0, 3);
    comparison_->setHorizontalHeaderLabels({"ggir", "converged", "robust"});
    comparison_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    comparison_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // As tall as its rows: the panel scrolls, the table inside it does not.
    comparison_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    comparison_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    comparison_->hide();
    layout->addWidget(comparison_);
    layout->addStretch();
    connect(session_, &Session::calibrationChanged, this, &ResultsPanel::update);
    connect(session_, &Session::recordingChanged, this, &ResultsPanel::update);
    update();
}

QString ResultsPanel::verdict() const {
    return verdict_->text();
}

// The verdict in bold, then the other findings, green when the coefficients are
// applied. A rejected fit's own verdict is already a note (CalibrationState::effective).
QString ResultsPanel::verdictHtml(const CalibrationResult& r) {
    QStringList rest;
    for (std::size_t i = 1; i < r.findings.size(); ++i)
        rest << QString::fromStdString(r.findings[i].sentence).toHtmlEscaped();
    const QString head = r.findings.empty()
                             ? QString()
                             : QString::fromStdString(r.findings.front().sentence).toHtmlEscaped();
    return QString("<div style='color:%1'><b>%2</b><br>%3</div>")
        .arg(r.accepted ? "#1a7f37" : "#cf222e", head, rest.join("<br>"));
}
QString ResultsPanel::summary() const {
    return summary_->text();
}

void ResultsPanel::update() {
    const bool fromFile = session_->source() == Session::Source::Given;
    const std::optional<CalibrationResult>& fit = session_->result();
    const CalibrationResult* r = fromFile || fit ? &session_->effective() : nullptr;
    if (!session_->hasRecording())
        status_->setText(tr("Open a recording."));
    else if (fromFile)
        status_->setText(tr("Coefficients from %1.").arg(session_->givenSource()));
    else if (!r)
        status_->setText(tr("Not calibrated yet: set the threshold, then Calibrate (F5)."));
    else if (session_->resultStale())
        status_->setText(
            tr("<b>Stale:</b> the settings changed since this %1 fit. Calibrate again (F5).")
                .arg(methodName(r->method)));
    else
        status_->setText(
            tr("%1 fit on the still windows selected now.").arg(methodName(r->method)));
    for (int a = 0; a < 3; ++a)
        for (int row = 0; row < kCoefficientRows; ++row) {
            auto* item = new QTableWidgetItem(r ? coefficientCell(*r, CoefficientRow(row), a)
                                                : QString("–"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, a, item);
        }
    if (r) {
        summary_->setText(summaryLines(*r).join("\n"));
        verdict_->setText(verdictHtml(*r));
    } else {
        summary_->clear();
        verdict_->clear();
    }
    reject_->setEnabled(fit && fit->accepted &&
                        !fromFile);  // the fit's own verdict, before any Reject
    if (!reject_->isEnabled() && reject_->isChecked()) {
        const QSignalBlocker block(reject_);
        reject_->setChecked(false);
    }
    fillComparison();
}

void ResultsPanel::fillComparison() {
    const auto& results = session_->comparison();
    comparison_->setVisible(!results.empty());
    if (results.empty()) return;
    QStringList rows;
    for (const char* a : kAxes)
        rows << tr("offset %1 (g)").arg(a);
    for (const char* a : kAxes)
        rows << tr("scale %1").arg(a);
    for (const char* a : kAxes)
        rows << tr("slope %1 (g/°C)").arg(a);
    rows << tr("error before (mg)") << tr("error after (mg)") << tr("uncertainty (mg)")
         << tr("iterations") << tr("verdict");
    comparison_->setRowCount(rows.size());
    comparison_->setVerticalHeaderLabels(rows);
    comparison_->setFixedHeight(comparison_->verticalHeader()->length() +
                                comparison_->horizontalHeader()->height() + 4);
    for (int col = 0; col < 3 && col < static_cast<int>(results.size()); ++col) {
        const CalibrationResult& r = results[static_cast<std::size_t>(col)];
        QStringList cells;
        for (int a = 0; a < 3; ++a)
            cells << (r.fitted ? number(r.coefficients.offsetG[a], 5) : "–");
        for (int a = 0; a < 3; ++a)
            cells << (r.fitted ? number(r.coefficients.scale[a], 5) : "–");
        for (int a = 0; a < 3; ++a)
            cells << (r.fitted && r.temperatureUsed
                          ? number(r.coefficients.temperatureCoefficientGPerC[a], 6)
                          : "–");
        cells << number(r.errorBeforeMg, 2) << number(r.errorAfterMg, 3) << uncertaintyText(r)
              << QString::number(r.iterations)
              << (r.accepted ? tr("accepted")
                  : r.fitted ? tr("refused")
                             : tr("not fitted"));
        for (int row = 0; row < cells.size(); ++row) {
            auto* item = new QTableWidgetItem(cells[row]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            comparison_->setItem(row, col, item);
        }
    }
}

}  // namespace accelcal::ui
