// SPDX-License-Identifier: GPL-3.0-or-later
#include "csv_import_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

#include "accelcal/coefficient_files.h"
#include "accelcal/read_option_text.h"
#include "text/csv_fields.h"

namespace accelcal::ui {
namespace {

const char* const kColumnNames[5] = {"time", "x", "y", "z", "temperature"};
constexpr int kPreviewLines = 12;

char delimiterOf(int index) {
    return index == 1 ? ',' : index == 2 ? ';' : index == 3 ? '\t' : 0;
}
int indexOfDelimiter(char d) {
    return d == ',' ? 1 : d == ';' ? 2 : d == '\t' ? 3 : 0;
}

// The delimiter the preview splits by: the chosen one, else the one the first lines use most.
char previewDelimiter(char chosen, const QStringList& lines) {
    if (chosen) return chosen;
    int best = 0;
    char pick = ',';
    for (char d : {',', ';', '\t'}) {
        int n = 0;
        for (const QString& l : lines)
            n += static_cast<int>(l.count(QChar(d)));
        if (n > best) best = n, pick = d;
    }
    return pick;
}

}  // namespace

QString CsvImportDialog::patternOf(const QString& path) {
    QString name = QFileInfo(path).fileName();
    name.replace(QRegularExpression("[0-9]"), "#");
    return name;
}

std::optional<ReadOptions> CsvImportDialog::remembered(const QString& path) {
    QSettings s;
    s.beginGroup("csvImport/" + patternOf(path).replace('/', '_'));
    if (!s.contains("units")) return std::nullopt;
    ReadOptions o;
    o.units = Units(s.value("units").toInt());
    o.delimiter = static_cast<char>(s.value("delimiter").toInt());
    o.rateHz = s.value("rateHz").toDouble();
    int* targets[5] = {&o.columns.time, &o.columns.x, &o.columns.y, &o.columns.z,
                       &o.columns.temperature};
    for (int c = 0; c < 5; ++c)
        *targets[c] = s.value(kColumnNames[c], -1).toInt();
    o.columns.noTime = s.value("noTime").toBool();
    o.columns.noTemperature = s.value("noTemperature").toBool();
    return o;
}

void CsvImportDialog::remember(const QString& path, const ReadOptions& o) {
    QSettings s;
    s.beginGroup("csvImport/" + patternOf(path).replace('/', '_'));
    s.setValue("units", int(o.units));
    s.setValue("delimiter", int(o.delimiter));
    s.setValue("rateHz", o.rateHz);
    const int values[5] = {o.columns.time, o.columns.x, o.columns.y, o.columns.z,
                           o.columns.temperature};
    for (int c = 0; c < 5; ++c)
        s.setValue(kColumnNames[c], values[c]);
    s.setValue("noTime", o.columns.noTime);
    s.setValue("noTemperature", o.columns.noTemperature);
}

CsvImportDialog::CsvImportDialog(const QString& path, const ReadOptions& start,
                                 const QString& problem, QWidget* parent)
    : QDialog(parent), path_(path) {
    setWindowTitle(tr("How to read %1").arg(QFileInfo(path).fileName()));
    // The first lines, read as the readers read (plain or gzip), never the whole file.
    try {
        const std::string head = firstBytes(path.toStdString(), 8192);
        lines_ = QString::fromStdString(head).split('\n');
        while (lines_.size() > kPreviewLines)
            lines_.removeLast();
        for (QString& l : lines_)
            l.remove('\r');
    } catch (const std::exception&) {
    }
    auto* layout = new QVBoxLayout(this);
    if (!problem.isEmpty()) {
        auto* why = new QLabel(tr("Read automatically, it gave: %1").arg(problem));
        why->setWordWrap(true);
        layout->addWidget(why);
    }
    preview_ = new QTableWidget;
    preview_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    preview_->setMinimumHeight(200);
    layout->addWidget(preview_);
    auto* form = new QFormLayout;
    const int chosen[5] = {start.columns.noTime ? -2 : start.columns.time, start.columns.x,
                           start.columns.y, start.columns.z,
                           start.columns.noTemperature ? -2 : start.columns.temperature};
    for (int c = 0; c < 5; ++c) {
        columns_[c] = new QComboBox;
        columns_[c]->addItem(tr("found by name"), -1);
        if (c == 0 || c == 4) columns_[c]->addItem(tr("none"), -2);
        for (int k = 0; k < 24; ++k)
            columns_[c]->addItem(tr("column %1").arg(k + 1), k);
        const int at = columns_[c]->findData(chosen[c]);
        columns_[c]->setCurrentIndex(at >= 0 ? at : 0);
        connect(columns_[c], &QComboBox::currentIndexChanged, this,
                &CsvImportDialog::refreshPreview);
        form->addRow(tr(kColumnNames[c]) + ":", columns_[c]);
    }
    units_ = new QComboBox;
    units_->addItems({tr("found from the magnitude"), tr("g"), tr("m/s²"), tr("mg")});
    units_->setCurrentIndex(int(start.units));
    units_->setToolTip(
        tr("Raw device counts are neither: export the file in g from the device's software"));
    form->addRow(tr("Units:"), units_);
    rate_ = new QDoubleSpinBox;
    rate_->setRange(0, 10000);
    rate_->setDecimals(3);
    rate_->setSuffix(" Hz");
    rate_->setSpecialValueText(tr("from the times"));
    rate_->setValue(start.rateHz);
    rate_->setToolTip(
        tr("Only for files without a time column: the samples are then start + i / rate"));
    form->addRow(tr("Rate:"), rate_);
    delimiter_ = new QComboBox;
    delimiter_->addItems({tr("found"), tr("comma"), tr("semicolon (decimal commas)"), tr("tab")});
    delimiter_->setCurrentIndex(indexOfDelimiter(start.delimiter));
    connect(delimiter_, &QComboBox::currentIndexChanged, this, &CsvImportDialog::refreshPreview);
    form->addRow(tr("Delimiter:"), delimiter_);
    layout->addLayout(form);
    command_ = new QLabel;
    command_->setWordWrap(true);
    command_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(command_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Read"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    connect(units_, &QComboBox::currentIndexChanged, this, &CsvImportDialog::refreshPreview);
    connect(rate_, &QDoubleSpinBox::valueChanged, this, &CsvImportDialog::refreshPreview);
    refreshPreview();
}

ReadOptions CsvImportDialog::options() const {
    ReadOptions o;
    o.units = Units(units_->currentIndex());
    o.delimiter = delimiterOf(delimiter_->currentIndex());
    o.rateHz = rate_->value();
    int* targets[5] = {&o.columns.time, &o.columns.x, &o.columns.y, &o.columns.z,
                       &o.columns.temperature};
    for (int c = 0; c < 5; ++c) {
        const int v = columns_[c]->currentData().toInt();
        *targets[c] = v >= 0 ? v : -1;
    }
    o.columns.noTime = columns_[0]->currentData().toInt() == -2;
    o.columns.noTemperature = columns_[4]->currentData().toInt() == -2;
    return o;
}

QString CsvImportDialog::commandLine() const {
    const ReadOptions o = options();
    QStringList columns, args;
    const int values[5] = {o.columns.time, o.columns.x, o.columns.y, o.columns.z,
                           o.columns.temperature};
    for (int c = 0; c < 5; ++c)
        if (values[c] >= 0) columns << QString("%1=%2").arg(kColumnNames[c]).arg(values[c] + 1);
    if (o.columns.noTime) columns << "time=none";
    if (o.columns.noTemperature) columns << "temperature=none";
    if (!columns.isEmpty()) args << "--columns " + columns.join(',');
    if (o.units != Units::Auto) args << QString("--units %1").arg(unitsName(o.units));
    if (o.rateHz > 0) args << QString("--rate %1").arg(o.rateHz);
    if (o.delimiter)
        args << QString("--delimiter %1")
                    .arg(o.delimiter == '\t' ? "tab" : QString(QChar(o.delimiter)));
    return args.join(' ');
}

void CsvImportDialog::refreshPreview() {
    const ReadOptions o = options();
    const char d = previewDelimiter(o.delimiter, lines_);
    int columns = 0;
    std::vector<std::vector<std::string>> rows;
    for (const QString& l : lines_) {
        if (l.isEmpty()) continue;
        std::vector<std::string> fields;
        if (d == ',') {
            fields = splitCsvLine(l.toStdString());
        } else {
            for (const QString& f : l.split(QChar(d)))
                fields.push_back(f.toStdString());
        }
        columns = std::max(columns, static_cast<int>(fields.size()));
        rows.push_back(std::move(fields));
    }
    preview_->setColumnCount(columns);
    preview_->setRowCount(static_cast<int>(rows.size()));
    // The header says what each column is taken as.
    QStringList headers;
    const int values[5] = {o.columns.time, o.columns.x, o.columns.y, o.columns.z,
                           o.columns.temperature};
    for (int k = 0; k < columns; ++k) {
        QString h = QString::number(k + 1);
        for (int c = 0; c < 5; ++c)
            if (values[c] == k) h += QString(": %1").arg(kColumnNames[c]);
        headers << h;
    }
    preview_->setHorizontalHeaderLabels(headers);
    for (int r = 0; r < static_cast<int>(rows.size()); ++r)
        for (int k = 0; k < static_cast<int>(rows[r].size()); ++k)
            preview_->setItem(
                r, k,
                new QTableWidgetItem(QString::fromStdString(rows[r][static_cast<std::size_t>(k)])));
    preview_->resizeColumnsToContents();
    const QString cli = commandLine();
    command_->setText(
        cli.isEmpty() ? tr("The same from the command line: no options (all found).")
                      : tr("The same from the command line: accelcal-cli calibrate %1 …").arg(cli));
}

}  // namespace accelcal::ui
