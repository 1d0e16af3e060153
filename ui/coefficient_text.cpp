// SPDX-License-Identifier: GPL-3.0-or-later
#include "coefficient_text.h"

#include <QCoreApplication>

#include <cmath>

namespace accelcal::ui {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("accelcal", text);
}
}  // namespace

QString decimalText(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QString("–");
}

QString coefficientRowName(CoefficientRow row) {
    switch (row) {
        case CoefficientRow::Offset:
            return tr("offset (g)");
        case CoefficientRow::Scale:
            return tr("scale");
        case CoefficientRow::TemperatureSlope:
            return tr("temp. slope (g/°C)");
        case CoefficientRow::Intercept:
            return tr("intercept (g)");
    }
    return {};
}

QString coefficientCell(const CalibrationResult& r, CoefficientRow row, int a) {
    if (!r.hasCoefficients()) return "–";
    const Coefficients& c = r.coefficients;
    const bool fit = r.coefficientsFrom.empty() && r.standardError.has_value();
    double value = 0, se = std::nan("");
    int decimals = 5;
    switch (row) {
        case CoefficientRow::Offset:
            value = c.offsetG[a];
            if (fit) se = r.standardError->offsetG[a];
            break;
        case CoefficientRow::Scale:
            value = c.scale[a];
            if (fit) se = r.standardError->scale[a];
            break;
        case CoefficientRow::TemperatureSlope:
            // Without temperature terms there is no slope: not a fitted zero.
            if (!c.usesTemperature()) return tr("– (no temperature)");
            value = c.temperatureCoefficientGPerC[a];
            if (fit) se = r.standardError->temperatureCoefficientGPerC[a];
            decimals = 6;
            break;
        case CoefficientRow::Intercept:
            value = toInterceptForm(c).interceptG[a];
            break;
    }
    QString s = decimalText(value, decimals);
    if (std::isfinite(se)) s += QString(" ± %1").arg(QString::number(se, 'g', 2));
    return s;
}

QString uncertaintyText(const CalibrationResult& r) {
    if (std::isinf(r.calibrationUncertaintyMg)) return tr("undetermined");
    if (std::isnan(r.calibrationUncertaintyMg)) return tr("not known");
    return tr("up to %1 mg").arg(decimalText(r.calibrationUncertaintyMg, 1));
}

QStringList summaryLines(const CalibrationResult& r) {
    QStringList lines;
    lines << tr("Error: %1 mg before, %2 mg after (mean | ||v|| − 1 | over the still windows)")
                 .arg(decimalText(r.errorBeforeMg, 2), decimalText(r.errorAfterMg, 2));
    lines << tr("||v||: mean %1 g, SD %2 mg before; mean %3 g, SD %4 mg after")
                 .arg(decimalText(r.normBefore.meanG, 4), decimalText(r.normBefore.sdMg, 1),
                      decimalText(r.normAfter.meanG, 4), decimalText(r.normAfter.sdMg, 1));
    lines << tr("Uncertainty: %1 (95 %, worst direction); %2 still windows in %3 distinct "
                "orientations")
                 .arg(uncertaintyText(r))
                 .arg(r.stillWindows)
                 .arg(r.distinctOrientations);
    if (r.coefficientsFrom.empty())
        lines << tr("Iterations: %1 (%2)")
                     .arg(r.iterations)
                     .arg(QString::fromStdString(r.stopReason));
    else
        lines << tr("Coefficients from %1").arg(QString::fromStdString(r.coefficientsFrom));
    lines << tr("Reference temperature: %1")
                 .arg(r.coefficients.usesTemperature()
                          ? tr("%1 °C").arg(r.coefficients.referenceTemperatureC, 0, 'f', 2)
                          : tr("none (no temperature terms)"));
    return lines;
}

}  // namespace accelcal::ui
