// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/study_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "accelcal/coefficient_forms.h"
#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "text/csv_fields.h"

namespace accelcal {

namespace fs = std::filesystem;

namespace {

std::string fileName(const std::string& path) {
    return fs::path(path).filename().string();
}

int lockOnce(int fd, int operation) {
    int rc;
    while ((rc = ::flock(fd, operation)) != 0 && errno == EINTR) {
    }
    return rc;
}

// No other run holds the folder: every partial file of ours older than now is a dead
// run's (SIGKILL, a power cut); newer ones may be another program's write in progress.
std::vector<std::string> removeDeadPartials(const fs::path& dir) {
    std::vector<std::string> removed;
    const auto lockTime = fs::file_time_type::clock::now();
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code e2;
        if (!isPartialFileName(name) || !it->is_regular_file(e2)) continue;
        if (it->last_write_time(e2) >= lockTime || e2) continue;
        if (fs::remove(it->path(), e2)) removed.push_back(it->path().string());
    }
    return removed;
}

// File names that more than one recording with coefficients has.
std::set<std::string> sharedRecordingNames(const std::vector<FileOutcome>& outcomes) {
    std::map<std::string, int> count;
    for (const FileOutcome& o : outcomes)
        if (!o.resultPath.empty() && !o.record.method.empty()) ++count[o.record.recording];
    std::set<std::string> shared;
    for (const auto& [name, n] : count)
        if (n > 1) shared.insert(name);
    return shared;
}

std::string number(double v, int decimals) {
    if (!std::isfinite(v)) return "";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace

const char* statusName(FileStatus s) {
    switch (s) {
        case FileStatus::Calibrated:
            return "calibrated";
        case FileStatus::Refused:
            return "refused";
        case FileStatus::Skipped:
            return "skipped";
        case FileStatus::Failed:
            return "failed";
        case FileStatus::Cancelled:
            return "cancelled";
        case FileStatus::NotRecording:
            return "skipped";
    }
    return "";
}

std::string outputStem(const std::string& input) {
    return fileName(input) + "." + pathTag(input);
}

std::string resultName(const std::string& input) {
    return outputStem(input) + kResultSuffix;
}

std::string reportName(const std::string& input) {
    return outputStem(input) + ".report.png";
}
std::string stillPointsName(const std::string& input) {
    return outputStem(input) + ".still-points.csv";
}

std::string correctedName(const std::string& input, CorrectedFormat format) {
    return outputStem(input) + correctedSuffix(format);
}

FolderLock::FolderLock(const std::string& dir, Kind kind) {
    const fs::path path =
        fs::path(dir) / (kind == Kind::Run ? ".accelcal-run.lock" : ".accelcal-tables.lock");
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, newFileMode());
    if (fd_ < 0)
        throw Error(path.string(), "",
                    std::string("cannot create the lock file: ") + std::strerror(errno),
                    "the --out folder must be writable");
    if (kind == Kind::Tables) {
        lockOnce(fd_, LOCK_EX);
        return;
    }
    if (lockOnce(fd_, LOCK_EX | LOCK_NB) == 0) {
        removed_ = removeDeadPartials(dir);
        lockOnce(fd_, LOCK_SH);  // converting lets other runs in now
    } else {
        lockOnce(fd_, LOCK_SH);  // another run is at work: its partial files are live
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

std::vector<FileOutcome> resultsIn(const std::string& dir, std::vector<std::string>& unreadable) {
    std::vector<FileOutcome> outcomes;
    for (const std::string& path : resultFilesIn(dir)) {
        FileOutcome o;
        o.resultPath = path;
        try {
            o.record = readCoefficients(path);
        } catch (const Error&) {
            unreadable.push_back(path);
            continue;
        }
        // The recording's own path when the result knows it (older results: the name).
        o.input = o.record.inputPath.empty() ? o.record.recording : o.record.inputPath;
        o.status = o.record.accepted ? FileStatus::Calibrated : FileStatus::Refused;
        o.message = o.record.qc;
        std::error_code ec;
        if (!o.record.inputPath.empty())
            for (CorrectedFormat format : kCorrectedFormats)
                if (const fs::path corrected = fs::path(dir) / correctedName(o.input, format);
                    fs::exists(corrected, ec))
                    o.correctedPath = corrected.string();
        outcomes.push_back(std::move(o));
    }
    return outcomes;
}

StudyTables writeStudyTables(const std::string& dir, const std::vector<FileOutcome>& thisRun,
                             const TableOptions& options) {
    const FolderLock lock(dir, FolderLock::Kind::Tables);
    std::vector<std::string> unreadable;
    std::vector<FileOutcome> stored = resultsIn(dir, unreadable);
    std::map<std::string, const FileOutcome*> byResult;
    for (const FileOutcome& o : stored)
        byResult[fs::path(o.resultPath).lexically_normal().string()] = &o;
    std::vector<FileOutcome> rows;
    std::set<std::string> shown;
    for (FileOutcome o : thisRun) {
        const std::string key =
            fs::path(o.resultPath.empty() ? (fs::path(dir) / resultName(o.input)).string()
                                          : o.resultPath)
                .lexically_normal()
                .string();
        const auto it = byResult.find(key);
        if (it != byResult.end() &&
            (o.status == FileStatus::Failed || o.status == FileStatus::Cancelled)) {
            // This run left the earlier result in place: its figures, and this run's word.
            const std::string why = o.message;
            const FileStatus status = o.status;
            const std::string input = o.input;
            o = *it->second;
            o.input = input;
            o.status = status;
            o.message = why + "; the earlier result stands: " + it->second->resultPath;
        }
        if (it != byResult.end()) shown.insert(key);
        // A recording is named by its absolute path, as a stored result names it, so a
        // row does not change form when summarize rebuilds the tables.
        o.input = canonicalInputPath(o.input);
        rows.push_back(std::move(o));
    }
    for (const FileOutcome& o : stored)
        if (!shown.count(fs::path(o.resultPath).lexically_normal().string())) rows.push_back(o);
    writeFileAtomically((fs::path(dir) / options.summaryName).string(), summaryCsv(rows));
    // GGIR's CSV: every result, in the results' order whatever this run was.
    writeFileAtomically((fs::path(dir) / options.ggirName).string(),
                        ggirCsv(stored, options.ggirAcceptedOnly));
    writeFileAtomically((fs::path(dir) / options.biobankName).string(), biobankFilesCsv(stored));
    const std::set<std::string> shared = sharedRecordingNames(stored);
    StudyTables tables{rows.size(), std::move(unreadable), {shared.begin(), shared.end()}, {}};
    std::set<std::string> seen;
    for (const FileOutcome& o : stored)
        if (const std::string why = ggirUnmatchableName(o.record.recording);
            !why.empty() && seen.insert(o.record.recording).second)
            tables.unmatchableNames.emplace_back(o.record.recording, why);
    return tables;
}

bool tablesBehindResults(const std::string& dir, const TableOptions& options) {
    std::error_code ec;
    fs::file_time_type oldestTable = fs::file_time_type::max();
    for (const std::string& name : {options.summaryName, options.ggirName}) {
        const fs::file_time_type t = fs::last_write_time(fs::path(dir) / name, ec);
        if (ec) return true;  // missing
        oldestTable = std::min(oldestTable, t);
    }
    for (const std::string& result : resultFilesIn(dir))
        if (fs::last_write_time(result, ec) > oldestTable && !ec) return true;
    return false;
}

bool ggirCsvAcceptedOnly(const std::string& dir, const TableOptions& options) {
    std::vector<std::string> unreadable;
    return ggirCsvAcceptedOnly(dir, options, resultsIn(dir, unreadable));
}

bool ggirCsvAcceptedOnly(const std::string& dir, const TableOptions& options,
                         const std::vector<FileOutcome>& results) {
    std::ifstream in(fs::path(dir) / options.ggirName, std::ios::binary);
    if (!in) return false;
    std::set<std::string> rows;  // the filename column
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line))
        if (const std::vector<std::string> fields = splitCsvLine(line); !fields.empty())
            rows.insert(fields.front());
    const std::set<std::string> shared = sharedRecordingNames(results);
    bool leftOut = false;
    for (const FileOutcome& o : results) {
        const CoefficientRecord& r = o.record;
        if (r.accepted || r.method.empty() || shared.count(r.recording) ||
            !ggirUnmatchableName(r.recording).empty())
            continue;
        if (rows.count(r.recording)) return false;
        leftOut = true;
    }
    return leftOut;
}

std::string summaryCsv(const std::vector<FileOutcome>& outcomes) {
    std::ostringstream csv;
    csv << "file,status,accepted,method,error_before_mg,error_after_mg,still_windows,considered_"
           "hours,"
           "calibration_uncertainty_mg,distinct_orientations,norm_mean_before_g,norm_mean_after_g,"
           "norm_sd_before_mg,norm_sd_after_mg,findings,coefficients_from,result,corrected,"
           "message\n";
    for (const FileOutcome& o : outcomes) {
        // Figures from a result: this run's, or an earlier one that stands (writeStudyTables).
        const bool has = !o.resultPath.empty() && !o.record.method.empty();
        const CoefficientRecord& r = o.record;
        std::string codes;
        for (const std::string& c : r.findingCodes)
            codes += (codes.empty() ? "" : " ") + c;
        // An undetermined fit's uncertainty is infinite: "inf", not an empty cell.
        const std::string uncertainty =
            std::isinf(r.calibrationUncertaintyMg) ? "inf" : number(r.calibrationUncertaintyMg, 2);
        csv << csvField(o.input) << ',' << statusName(o.status) << ','
            << (has ? (r.accepted ? "yes" : "no") : "") << ',' << (has ? r.method : "") << ','
            << (has ? number(r.errorBeforeMg, 3) : "") << ','
            << (has ? number(r.errorAfterMg, 3) : "") << ','
            << (has ? std::to_string(r.stillWindows) : "") << ','
            << (has ? number(r.consideredHours, 2) : "") << ',' << (has ? uncertainty : "") << ','
            << (has ? std::to_string(r.distinctOrientations) : "") << ','
            << (has ? number(r.normBefore.meanG, 5) : "") << ','
            << (has ? number(r.normAfter.meanG, 5) : "") << ','
            << (has ? number(r.normBefore.sdMg, 2) : "") << ','
            << (has ? number(r.normAfter.sdMg, 2) : "") << ',' << csvField(has ? codes : "") << ','
            << csvField(has ? r.coefficientsFrom : "") << ',' << csvField(has ? o.resultPath : "")
            << ',' << csvField(has ? o.correctedPath : "") << ',' << csvField(o.message) << '\n';
    }
    return csv.str();
}

std::string biobankFilesCsv(const std::vector<FileOutcome>& outcomes) {
    std::string csv = biobankFilesCsvHeader();
    for (const FileOutcome& o : outcomes)
        if (!o.resultPath.empty() && o.record.accepted && !o.record.inputPath.empty())
            csv += biobankFilesCsvRow(o.record.inputPath, o.record.coefficients);
    return csv;
}

std::string ggirCsv(const std::vector<FileOutcome>& outcomes, bool acceptedOnly) {
    std::string csv = ggirCsvHeader();
    // A row for every file with coefficients: a failed or interrupted file has them when
    // an earlier result of it stands (writeStudyTables), and none otherwise. GGIR picks
    // a row by file name alone: a name two recordings share gets no row (GGIR then fits
    // them itself) rather than one GGIR could give to the other recording; nor does a
    // name GGIR would read otherwise.
    const std::set<std::string> shared = sharedRecordingNames(outcomes);
    for (const FileOutcome& o : outcomes)
        if (!o.resultPath.empty() && !o.record.method.empty() &&
            !shared.count(o.record.recording) && ggirUnmatchableName(o.record.recording).empty() &&
            (o.record.accepted || !acceptedOnly))
            csv += ggirCsvRow(o.record);
    return csv;
}

}  // namespace accelcal
