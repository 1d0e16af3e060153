// SPDX-License-Identifier: GPL-3.0-or-later
// What the benchmarks of the window (bench_gui, bench_study) share: their arguments and
// this process's resident memory, measured in their own process.
#pragma once

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QStringList>

namespace accelcal::bench {

/// `[--quick] [--work DIR]`: a short run for the smoke test, and where the data go
/// (made when missing; default bench-data).
struct GuiBenchArgs {
    bool quick = false;
    QString work;
};
inline GuiBenchArgs guiBenchArgs(const QCoreApplication& app) {
    const QStringList args = app.arguments();
    const int w = args.indexOf("--work");
    GuiBenchArgs a{args.contains("--quick"),
                   w > 0 && w + 1 < args.size() ? args[w + 1] : QString("bench-data")};
    QDir().mkpath(a.work);
    return a;
}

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
