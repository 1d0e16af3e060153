// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/coefficient_choice.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/result_json.h"

namespace accelcal {
namespace {

namespace fs = std::filesystem;

std::string named(const std::string& serial) {
    return "'" + serial + "'";
}

// The time between two recordings, 0 when they overlap; infinite when either is unknown.
double gapS(const CoefficientRecord& r, const CoefficientTarget& t) {
    if (!std::isfinite(r.startS) || !std::isfinite(t.firstS))
        return std::numeric_limits<double>::infinity();
    const double rEnd = std::isfinite(r.endS) ? r.endS : r.startS;
    const double tEnd = std::isfinite(t.lastS) ? t.lastS : t.firstS;
    return std::max({0.0, r.startS - tEnd, t.firstS - rEnd});
}

std::string fromText(const CoefficientRecord& r) {
    return r.recording.empty() ? r.source : r.source + ", fitted on " + r.recording;
}

}  // namespace

GivenCoefficients givenFromRecord(const CoefficientRecord& record, const CoefficientTarget& target,
                                  bool anyDevice) {
    GivenCoefficients given{record.coefficients, record.source,    record.calibrationUncertaintyMg,
                            record.notes,        record.recording, record.serial};
    if (record.serial.empty() || target.serial.empty()) {
        given.findings.push_back(makeFinding(
            finding::kDeviceNotChecked, FindingKind::Warning,
            "Whether they are of this device was not checked: %s does not say its serial.",
            record.serial.empty() ? "the coefficient file" : "this recording"));
    } else if (record.serial != target.serial) {
        const bool allowed = anyDevice;
        given.findings.push_back(
            makeFinding(allowed ? finding::kOtherDeviceAllowed : finding::kOtherDevice,
                        allowed ? FindingKind::Warning : FindingKind::Refusal,
                        "They are of another device: serial %s, this recording's is %s%s.",
                        named(record.serial).c_str(), named(target.serial).c_str(),
                        allowed ? " (applied anyway: --any-device)"
                                : " (accelcal-cli's --any-device applies them anyway)"));
    }
    return given;
}

CoefficientRecord nearestOfSameDevice(const std::string& folder, const CoefficientTarget& target) {
    if (target.serial.empty())
        throw Error(target.path, "",
                    "the recording does not say its device serial, so no result in " + folder +
                        " can be chosen for it",
                    "give one coefficient file (--coefficients FILE) instead of a folder");
    const std::string targetPath = target.path.empty() ? "" : canonicalInputPath(target.path);
    std::optional<CoefficientRecord> best;
    double bestGapS = 0;
    std::size_t sameSerial = 0;
    for (const std::string& path : resultFilesIn(folder)) {
        CoefficientRecord r;
        try {
            r = readCoefficients(path);
        } catch (const Error&) {
            continue;  // not a result we can read: not a candidate
        }
        if (r.serial != target.serial) continue;
        ++sameSerial;
        // Only coefficients fitted on a recording's own data and accepted there, and of
        // another recording: the target's own earlier result is no rescue for it.
        if (!r.accepted || !fittedOnOwnData(r) ||
            (!targetPath.empty() && r.inputPath == targetPath))
            continue;
        const double gap = gapS(r, target);
        if (!best || gap < bestGapS) {  // the folder's name order breaks ties
            best = std::move(r);
            bestGapS = gap;
        }
    }
    if (!best)
        throw Error(folder, "",
                    "no accepted result of device serial " + named(target.serial) + " in it (" +
                        std::to_string(sameSerial) + " result" + (sameSerial == 1 ? "" : "s") +
                        " of that serial, none accepted on a recording of its own)",
                    "calibrate another recording of this device into it first");
    best->source = fromText(*best);
    if (std::isfinite(bestGapS))
        best->notes.push_back(
            makeFinding(finding::kFromSameDevice, FindingKind::Note,
                        "Chosen as the accepted result of serial %s nearest in time (%.1f days "
                        "apart).",
                        named(target.serial).c_str(), bestGapS / 86400));
    else
        best->notes.push_back(makeFinding(
            finding::kFromSameDevice, FindingKind::Note,
            "Chosen as the accepted result of serial %s (the times cannot be compared).",
            named(target.serial).c_str()));
    return *best;
}

GivenCoefficients givenCoefficientsFor(const std::string& fileOrFolder,
                                       const CoefficientTarget& target, bool anyDevice) {
    std::error_code ec;
    if (fs::is_directory(fileOrFolder, ec))
        return givenFromRecord(nearestOfSameDevice(fileOrFolder, target), target, anyDevice);
    return givenFromRecord(
        readCoefficients(fileOrFolder, fs::path(target.path).filename().string()), target,
        anyDevice);
}

}  // namespace accelcal
