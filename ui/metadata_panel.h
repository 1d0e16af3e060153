// SPDX-License-Identifier: GPL-3.0-or-later
// What the file says and what reading it found: device, serial, rates, start, duration,
// gaps, temperature, and the reader's notes.
#pragma once

#include <QFormLayout>
#include <QLabel>
#include <QWidget>

#include "session.h"

namespace accelcal::ui {

class MetadataPanel : public QWidget {
    Q_OBJECT
public:
    explicit MetadataPanel(Session* session, QWidget* parent = nullptr);
    /// The value shown for a row ("Device", "Serial", ...), for tests.
    QString value(const QString& row) const;

private:
    void update();
    void setRow(const QString& row, const QString& value, const QString& tip = {});
    Session* session_;
    QFormLayout* form_;
    QMap<QString, QLabel*> rows_;
};

}  // namespace accelcal::ui
