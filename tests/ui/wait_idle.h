// SPDX-License-Identifier: GPL-3.0-or-later
// The GUI tests wait for the session's background work (a read, a fit, an export) with
// the event loop running, as the window does.
#pragma once

#include <QElapsedTimer>
#include <QtTest>

#include "session.h"

namespace accelcal::test {

/// True when the session's work has ended within ms; settleMs more of the event loop
/// after it lets the views take in what it made.
inline bool waitUntilIdle(const ui::Session& session, int ms, int settleMs = 0) {
    QElapsedTimer t;
    t.start();
    while (session.busy() && t.elapsed() < ms)
        QTest::qWait(10);
    if (settleMs > 0) QTest::qWait(settleMs);
    return !session.busy();
}

}  // namespace accelcal::test
