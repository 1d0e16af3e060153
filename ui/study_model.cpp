// SPDX-License-Identifier: GPL-3.0-or-later
#include "study_model.h"

#include <QBrush>
#include <QColor>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <set>

#include "accelcal/findings.h"

namespace accelcal::ui {
namespace {

// Unknown numbers sort after every known one, whichever way the column is sorted by
// the view: a large key keeps them together at one end.
constexpr double kUnknownKey = 1e300;

QString number(double v, int decimals) {
    if (std::isinf(v)) return QStringLiteral("∞");
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QString();
}

double key(double v) {
    return std::isnan(v) ? kUnknownKey : v;
}

bool pooled(const StudyEntry& e) {
    const auto& codes = e.record.findingCodes;
    return std::find(codes.begin(), codes.end(), finding::kPooled) != codes.end();
}

QString coefficientsFrom(const StudyEntry& e) {
    const CoefficientRecord& r = e.record;
    if (!r.coefficientsFrom.empty())
        return QObject::tr("given: %1").arg(QString::fromStdString(r.coefficientsFrom));
    if (r.method.empty() || !e.fitted) return QObject::tr("none: not fitted");
    return (pooled(e) ? QObject::tr("pooled fit (%1)") : QObject::tr("own fit (%1)"))
        .arg(QString::fromStdString(r.method));
}

QString sphereTip(const StudyEntry& e) {
    QString tip = QObject::tr(
                      "Range of the still means on each axis (the sphere test asks "
                      "for beyond ±%1 g on both sides):")
                      .arg(e.sphereCriterionG);
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        tip += QStringLiteral("\n%1: %2 to %3 g")
                   .arg(QLatin1String(axes[a]), number(e.sphere[a].minG, 2),
                        number(e.sphere[a].maxG, 2));
    return tip;
}

}  // namespace

StudyStatus studyStatus(const StudyEntry& e) {
    if (e.record.accepted) return StudyStatus::Accepted;
    return e.verdict() == finding::kNotCalibrated ? StudyStatus::NotCalibrated
                                                  : StudyStatus::Refused;
}

StudyModel::StudyModel(QObject* parent) : QAbstractTableModel(parent) {}

void StudyModel::setStudy(Study study) {
    beginResetModel();
    study_ = std::move(study);
    endResetModel();
}

int StudyModel::rowOf(const std::string& resultPath) const {
    for (std::size_t i = 0; i < study_.entries.size(); ++i)
        if (study_.entries[i].resultPath == resultPath) return static_cast<int>(i);
    return -1;
}

void StudyModel::updateEntry(StudyEntry entry) {
    const int row = rowOf(entry.resultPath);
    if (row < 0) return;
    study_.entries[static_cast<std::size_t>(row)] = std::move(entry);
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

QStringList StudyModel::serials() const {
    std::set<std::string> seen;
    for (const StudyEntry& e : study_.entries)
        if (!e.record.serial.empty()) seen.insert(e.record.serial);
    QStringList list;
    for (const std::string& s : seen)
        list << QString::fromStdString(s);
    return list;
}

int StudyModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(study_.entries.size());
}

int StudyModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant StudyModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const StudyEntry& e = entry(index.row());
    const CoefficientRecord& r = e.record;
    const auto text = [](const std::string& s) { return QString::fromStdString(s); };
    if (role == EntryRole) return index.row();
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case Status:
                return text(e.verdict());
            case Reason:
                return text(e.reason());
            case ErrorBefore:
                return number(r.errorBeforeMg, 2);
            case ErrorAfter:
                return number(r.errorAfterMg, 2);
            case Uncertainty:
                return number(r.calibrationUncertaintyMg, 2);
            case StillHours:
                return number(e.stillHours, 1);
            case Device:
                return text(e.device);
            case Serial:
                return text(r.serial);
            case Start:
                return text(e.startText);
            case CoefficientsFrom:
                return coefficientsFrom(e);
            case Sphere:
                return {};  // drawn by the glyph delegate
            case Review:
                return text(e.reviewReason);
            case Recording:
                return QFileInfo(text(e.recordingPath())).fileName();
        }
    }
    if (role == SortRole) {
        switch (index.column()) {
            case Status:
                return static_cast<int>(studyStatus(e));
            case ErrorBefore:
                return key(r.errorBeforeMg);
            case ErrorAfter:
                return key(r.errorAfterMg);
            case Uncertainty:
                return key(r.calibrationUncertaintyMg);
            case StillHours:
                return key(e.stillHours);
            case Start:
                return key(r.startS);
            case Sphere: {  // the least covered side first
                double worst = kUnknownKey;
                for (const auto& axis : e.sphere)
                    worst = std::min({worst, std::isnan(axis.minG) ? 0 : -axis.minG,
                                      std::isnan(axis.maxG) ? 0 : axis.maxG});
                return worst;
            }
            default:
                return data(index, Qt::DisplayRole);
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (index.column()) {
            case Status:
                return text(r.qc);
            case Reason:
                return text(r.qc);
            case ErrorBefore:
                return tr(
                    "Mean distance of the still means from the 1 g sphere before "
                    "calibration (mg)");
            case ErrorAfter:
                return r.accepted ? tr("The same with the coefficients applied (mg)")
                                  : tr("The same with the refused fit's coefficients, which "
                                       "were not applied (mg); empty when nothing was fitted");
            case Uncertainty:
                return tr(
                    "How far the calibrated values could be off through the fit's own "
                    "uncertainty (mg); ∞ when the still windows cannot determine it");
            case StillHours:
                return tr("Hours of still windows the fit used");
            case Start:
                return tr("The recording's first sample, on its own clock");
            case CoefficientsFrom:
                return r.coefficientsFrom.empty() ? tr("Fitted on this recording's still windows")
                                                  : text(r.coefficientsFrom);
            case Sphere:
                return sphereTip(e);
            case Review:
                return e.reviewedAt.empty() ? tr("As the command line wrote it")
                                            : tr("Changed by a person on %1 (UTC): %2")
                                                  .arg(text(e.reviewedAt), text(e.reviewReason));
            case Recording:
                return text(e.recordingPath());
            default:
                return {};
        }
    }
    if (role == Qt::ForegroundRole && index.column() == ErrorAfter && !r.accepted)
        return QBrush(QColor(0x80, 0x80, 0x80));  // a figure of coefficients not applied
    if (role == Qt::ForegroundRole && index.column() == Status) {
        switch (studyStatus(e)) {
            case StudyStatus::Accepted:
                return QBrush(QColor(0x1b, 0x7a, 0x2e));
            case StudyStatus::Refused:
                return QBrush(QColor(0xb0, 0x20, 0x20));
            case StudyStatus::NotCalibrated:
                return QBrush(QColor(0x80, 0x80, 0x80));
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() >= ErrorBefore &&
        index.column() <= StillHours)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant StudyModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
            case Status:
                return tr("What the result did: calibrated, refused, not calibrated...");
            case Reason:
                return tr("The first refusal's code, else the first warning's");
            case ErrorBefore:
                return tr(
                    "Mean distance of the still means from the 1 g sphere before "
                    "calibration (mg)");
            case ErrorAfter:
                return tr(
                    "The same with the coefficients (mg); greyed where they were not "
                    "applied (a refused fit)");
            case Uncertainty:
                return tr(
                    "How far the calibrated values could be off through the fit's own "
                    "uncertainty (mg, 95 %)");
            case StillHours:
                return tr("Hours of still windows the fit used");
            case Start:
                return tr("The recording's first sample, on its own clock");
            case Sphere:
                return tr(
                    "Per axis (x, y, z from the top) the range of the still means against "
                    "±1 g; green when both sides pass the sphere test");
            case Review:
                return tr("Why a person changed the result, if one did");
            default:
                return {};
        }
    }
    if (role != Qt::DisplayRole) return {};
    switch (section) {
        case Status:
            return tr("Status");
        case Reason:
            return tr("Why");
        case ErrorBefore:
            return tr("Before (mg)");
        case ErrorAfter:
            return tr("After (mg)");
        case Uncertainty:
            return tr("Uncertainty (mg)");
        case StillHours:
            return tr("Still (h)");
        case Device:
            return tr("Device");
        case Serial:
            return tr("Serial");
        case Start:
            return tr("Start");
        case CoefficientsFrom:
            return tr("Coefficients from");
        case Sphere:
            return tr("Sphere");
        case Review:
            return tr("Reviewed");
        case Recording:
            return tr("Recording");
    }
    return {};
}

}  // namespace accelcal::ui
