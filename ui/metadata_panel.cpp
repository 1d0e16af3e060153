// SPDX-License-Identifier: GPL-3.0-or-later
#include "metadata_panel.h"

#include <QFileInfo>

#include "accelcal/datetime.h"

namespace accelcal::ui {

namespace {
// Where a long name without spaces may wrap: after _ . - / (a zero-width space).
QString breakable(QString s) {
    for (const QString& c : {QString("_"), QString("."), QString("-"), QString("/")})
        s.replace(c, c + QChar(0x200B));
    return s;
}
}  // namespace

MetadataPanel::MetadataPanel(Session* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    form_ = new QFormLayout(this);
    connect(session_, &Session::recordingChanged, this, &MetadataPanel::update);
    setRow(tr("File"), tr("(none: open a recording, or drop one here)"));
}

void MetadataPanel::setRow(const QString& row, const QString& value, const QString& tip) {
    QLabel* label = rows_.value(row);
    if (!label) {
        label = new QLabel;
        label->setWordWrap(true);
        // Wrapped to the panel's width, never widening it (a long file name or note).
        label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form_->addRow(row + ":", label);
        rows_.insert(row, label);
    }
    label->setText(value);
    if (!tip.isEmpty()) label->setToolTip(tip);
}

QString MetadataPanel::value(const QString& row) const {
    const QLabel* label = rows_.value(row);
    return label ? label->text() : QString();
}

void MetadataPanel::update() {
    const auto r = session_->recording();
    if (!r) return;
    const RecordingInfo& i = r->info;
    const Timeline& tl = session_->features().timeline;
    auto orDash = [](const std::string& s) {
        return s.empty() ? QString("–") : QString::fromStdString(s);
    };
    setRow(tr("File"), breakable(QFileInfo(session_->path()).fileName()), session_->path());
    setRow(tr("Format"), orDash(i.format));
    setRow(tr("Device"), orDash(i.device));
    setRow(tr("Serial"), orDash(i.serial));
    setRow(tr("Rate"),
           tr("%1 Hz nominal, %2 Hz measured")
               .arg(i.nominalRateHz, 0, 'g', 6)
               .arg(tl.measuredRateHz, 0, 'f', 3),
           tr("Nominal: what the file says (or its first timestamps). Measured: samples per second "
              "outside gaps."));
    setRow(tr("Start"), QString::fromStdString(formatIsoDateTime(tl.firstS, 3)));
    setRow(tr("End"), QString::fromStdString(formatIsoDateTime(tl.lastS, 3)));
    setRow(tr("Duration"),
           tr("%1 h (%2 samples)").arg(tl.durationS() / 3600, 0, 'f', 2).arg(tl.samples));
    setRow(tr("Gaps"),
           tl.gaps.empty() ? tr("none")
                           : tr("%1, %2 s in all").arg(tl.gaps.size()).arg(tl.gapTotalS, 0, 'f', 1),
           tr("Steps between samples longer than two sample periods; windows they touch are not "
              "used."));
    setRow(tr("Temperature"), i.hasTemperature ? tr("yes") : tr("no"));
    setRow(tr("Clock"), orDash(i.timeZone), tr("Times are shown on the recording's own clock."));
    setRow(tr("Units"), orDash(i.units));
    QStringList notes;
    for (const std::string& n : recordingNotes(i, tl))
        notes << QString::fromStdString(n);
    setRow(tr("Notes"), notes.isEmpty() ? tr("none") : notes.join("\n"));
}

}  // namespace accelcal::ui
