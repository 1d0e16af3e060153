// SPDX-License-Identifier: GPL-3.0-or-later
// Runs accelcal-cli as a user would, for the command-line tests.
#pragma once

#include <QDir>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>

namespace accelcal::test {

struct CliRun {
    int exitCode = -1;
    QString out, err;
};

/// Runs accelcal-cli with args; without: environment variables to unset (DISPLAY...);
/// inChild: run in the child before accelcal-cli starts (resource limits, say).
inline CliRun cli(const QStringList& args, const QStringList& without = {},
                  const std::function<void()>& inChild = {}) {
    QProcess p;
    if (inChild) p.setChildProcessModifier(inChild);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const QString& name : without)
        env.remove(name);
    p.setProcessEnvironment(env);
    p.start(ACCELCAL_CLI, args);
    if (!p.waitForFinished(120000)) {
        p.kill();
        return {};
    }
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

/// The output of a recording in a results folder: DIR/<file name>.<tag><suffix>, where
/// tag is the 8 hex digits of the recording's path (batch.h); "" when there is not
/// exactly one.
inline QString outputOf(const QString& dir, const QString& fileName, const QString& suffix) {
    const QStringList found = QDir(dir).entryList({fileName + ".????????" + suffix},
                                                  QDir::Files | QDir::Hidden, QDir::Name);
    return found.size() == 1 ? QDir(dir).filePath(found.front()) : QString();
}

inline nlohmann::json readJson(const QString& path) {
    std::ifstream in(path.toStdString());
    return nlohmann::json::parse(in);
}

}  // namespace accelcal::test
