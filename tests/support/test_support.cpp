// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "accelcal/error.h"

namespace accelcal::test {

std::string sharedDir() {
    const QString dir = qEnvironmentVariable("ACCELCAL_SHARED_DIR");
    if (dir.isEmpty() || !QFileInfo(dir).isDir()) return {};
    return QDir(dir).absolutePath().toStdString();
}

std::string sharedPath(const std::string& relative) {
    const std::string dir = sharedDir();
    if (dir.empty()) return {};
    const std::string path = dir + "/" + relative;
    return QFileInfo::exists(QString::fromStdString(path)) ? path : std::string();
}

StillPoints readGgirStillWindows(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(in, line);
    const bool withTemperature = line.find("temperature") != std::string::npos;
    StillPoints p;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::stringstream fields(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(fields, cell, ','))
            v.push_back(std::stod(cell));
        p.meanG.push_back({v.at(1), v.at(2), v.at(3)});
        if (withTemperature) p.temperatureC.push_back(v.at(7));
    }
    return p;
}

Recording readAllSamples(const std::string& path, const ReadOptions& options) {
    auto reader = openRecording(path, options);
    Recording r;
    SampleChunk chunk;
    SampleChunk& all = r.samples;
    while (reader->read(chunk)) {
        // Each chunk starts its own runs: merged where the offset goes on.
        for (const SampleChunk::ClockRun& run : chunk.clockRuns)
            if (all.clockRuns.empty() || all.clockRuns.back().writeOffsetS != run.writeOffsetS)
                all.clockRuns.push_back({all.size() + run.first, run.writeOffsetS});
        all.timeS.insert(all.timeS.end(), chunk.timeS.begin(), chunk.timeS.end());
        all.x.insert(all.x.end(), chunk.x.begin(), chunk.x.end());
        all.y.insert(all.y.end(), chunk.y.begin(), chunk.y.end());
        all.z.insert(all.z.end(), chunk.z.begin(), chunk.z.end());
        all.temperatureC.insert(all.temperatureC.end(), chunk.temperatureC.begin(),
                                chunk.temperatureC.end());
    }
    r.info = reader->info();
    return r;
}

std::string readError(const std::string& path, const ReadOptions& options) {
    try {
        readAllSamples(path, options);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

QByteArray sha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(&f);
    return hash.result().toHex();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

double calibrationFunctionDistanceG(const Coefficients& fitted, const Coefficients& truth,
                                    double t0, double t1) {
    double worst = 0;
    for (int a = 0; a < 3; ++a)
        for (double raw : {-1.0, 1.0})
            for (double t : {t0, t1})
                worst =
                    std::max(worst, std::fabs(fitted.apply(a, raw, t) - truth.apply(a, raw, t)));
    return worst;
}

}  // namespace accelcal::test
