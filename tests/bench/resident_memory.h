// SPDX-License-Identifier: GPL-3.0-or-later
// This process's resident memory now, for the benchmarks that measure the window in
// their own process (bench_gui, bench_study).
#pragma once

#include <QByteArray>
#include <QFile>

namespace accelcal::bench {

/// VmRSS of /proc/self/status, in MB (0 when it cannot be read).
inline double residentMb() {
    QFile f("/proc/self/status");
    if (!f.open(QIODevice::ReadOnly)) return 0;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').first().toDouble() / 1024;
    return 0;
}

}  // namespace accelcal::bench
