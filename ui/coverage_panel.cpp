// SPDX-License-Identifier: GPL-3.0-or-later
#include "coverage_panel.h"

#include <QFormLayout>

namespace accelcal::ui {

CoveragePanel::CoveragePanel(Session* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    auto* form = new QFormLayout(this);
    still_ = new QLabel("–");
    still_->setWordWrap(true);
    still_->setToolTip(tr(
        "Complete windows whose three SDs are below the threshold and whose |means| are below the "
        "guard; flat or repeated windows (fills, a stuck sensor) are left out."));
    hours_ = new QLabel("–");
    hours_->setToolTip(tr("Hours of still data: still windows times the window length."));
    form->addRow(tr("Still windows:"), still_);
    form->addRow(tr("Still data:"), hours_);
    const char* names[3] = {"x:", "y:", "z:"};
    for (int a = 0; a < 3; ++a) {
        axes_[a] = new QLabel("–");
        axes_[a]->setTextFormat(Qt::RichText);
        axes_[a]->setToolTip(tr(
            "The smallest and largest still mean on this axis. The fit needs some below -0.3 g and "
            "some above +0.3 g on every axis (the sphere test)."));
        form->addRow(tr(names[a]), axes_[a]);
    }
    verdict_ = new QLabel("–");
    verdict_->setWordWrap(true);
    verdict_->setTextFormat(Qt::RichText);
    form->addRow(verdict_);
    connect(session_, &Session::selectionChanged, this, &CoveragePanel::update);
}

void CoveragePanel::update() {
    const StillSelection& s = session_->still();
    still_->setText(
        s.excludedWindows == 0
            ? tr("%1 of %2 complete windows").arg(s.windows.size()).arg(s.completeWindows)
            : tr("%1 of %2 complete windows (%3 excluded by hand)")
                  .arg(s.windows.size())
                  .arg(s.completeWindows)
                  .arg(s.excludedWindows));
    hours_->setText(tr("%1 h").arg(s.stillHours(), 0, 'f', 2));
    const auto& coverage = session_->coverage();
    const double c = session_->sphereCriterionG();
    covered_ = !s.windows.empty();
    for (int a = 0; a < 3; ++a) {
        const bool ok = !s.windows.empty() && coverage[a].covered();
        covered_ = covered_ && ok;
        const QString range = s.windows.empty() ? tr("no still windows")
                                                : tr("%1 to %2 g")
                                                      .arg(coverage[a].minG, 0, 'f', 2)
                                                      .arg(coverage[a].maxG, 0, 'f', 2);
        axes_[a]->setText(
            QString("<span style='color:%1'>%2</span> %3")
                .arg(ok ? "#1a7f37" : "#cf222e", ok ? "&#10004;" : "&#10008;", range));
    }
    if (covered_) {
        verdict_->setText(QString("<span style='color:#1a7f37'>%1</span>")
                              .arg(tr("The still windows cover the sphere (every axis below -%1 g "
                                      "and above +%1 g).")
                                       .arg(c)));
    } else {
        QStringList missing;
        for (const std::string& m : describeMissingCoverage(coverage, c))
            missing << QString::fromStdString(m);
        if (s.windows.empty()) missing = {tr("no still windows")};
        verdict_->setText(QString("<span style='color:#cf222e'>%1</span>")
                              .arg(tr("Not covered: %1.").arg(missing.join("; "))));
    }
}

}  // namespace accelcal::ui
