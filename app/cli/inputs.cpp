// SPDX-License-Identifier: GPL-3.0-or-later
#include "inputs.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "accelcal/readers.h"
#include "arguments.h"

namespace accelcal::cli {

namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

// A name with one of the extensions, and not one of the files accelcal writes itself.
bool hasRecordingExtension(const std::string& fileName,
                           const std::vector<std::string>& extensions) {
    std::string n = lower(fileName);
    if (endsWith(n, ".gz")) n.resize(n.size() - 3);
    if (endsWith(n, ".corrected.csv") || n.rfind("accelcal-", 0) == 0) return false;
    for (std::string ext : extensions) {
        ext = lower(ext);
        if (endsWith(ext, ".gz")) ext.resize(ext.size() - 3);
        if (endsWith(n, "." + ext)) return true;
    }
    return false;
}

class Collector {
public:
    Collector(const InputOptions& options, Inputs& out) : options_(options), out_(out) {}

    void argument(const std::string& a) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) return folder(a);
        if (fs::exists(a, ec) || a.find_first_of("*?[") == std::string::npos) {
            out_.recordings.push_back(a);  // named on its own: always run
            return;
        }
        glob_t matches{};
        if (::glob(a.c_str(), 0, nullptr, &matches) == 0) {
            std::vector<std::string> found;
            for (std::size_t i = 0; i < matches.gl_pathc; ++i)
                found.push_back(matches.gl_pathv[i]);
            std::sort(found.begin(), found.end());
            for (const std::string& p : found) {
                if (fs::is_directory(p, ec))
                    folder(p);
                else
                    candidate(p);
            }
        } else {
            out_.recordings.push_back(a);  // no match: the run says so
        }
        ::globfree(&matches);
    }

private:
    void folder(const fs::path& dir) {
        std::vector<std::string> found;
        std::error_code ec;
        auto add = [&](const fs::directory_entry& e) {
            if (e.is_regular_file(ec)) found.push_back(e.path().string());
        };
        if (options_.recursive) {
            for (fs::recursive_directory_iterator
                     it(dir, fs::directory_options::skip_permission_denied, ec),
                 end;
                 !ec && it != end; it.increment(ec))
                add(*it);
        } else {
            for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
                add(*it);
        }
        std::sort(found.begin(), found.end());
        for (const std::string& p : found)
            candidate(p);
    }

    void candidate(const std::string& path) {
        if (!hasRecordingExtension(fs::path(path).filename().string(), options_.extensions)) return;
        std::string why;
        if (looksLikeRecordingFile(path, why))
            out_.recordings.push_back(path);
        else
            out_.skipped.push_back({path, why});
    }

    const InputOptions& options_;
    Inputs& out_;
};

}  // namespace

std::vector<std::string> parseExtensions(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        std::string item = list.substr(start, comma - start);
        if (!item.empty() && item[0] == '.') item.erase(0, 1);
        if (item.empty()) throw UsageError("--extensions: an empty extension in '" + list + "'");
        out.push_back(item);
        start = comma + 1;
    }
    return out;
}

Inputs expandInputs(const std::vector<std::string>& arguments,
                    const std::vector<std::string>& listFiles, const InputOptions& options) {
    Inputs out;
    Collector collect(options, out);
    for (const std::string& a : arguments)
        collect.argument(a);
    for (const std::string& list : listFiles) {
        std::ifstream in(list);
        if (!in) throw UsageError("--list: cannot read " + list);
        std::string line;
        while (std::getline(in, line)) {
            while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
                line.pop_back();
            std::size_t start = 0;
            while (start < line.size() && std::isspace(static_cast<unsigned char>(line[start])))
                ++start;
            line.erase(0, start);
            if (!line.empty() && line[0] != '#') collect.argument(line);
        }
    }
    return out;
}

}  // namespace accelcal::cli
