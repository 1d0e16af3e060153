// SPDX-License-Identifier: GPL-3.0-or-later
#include "inputs.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "arguments.h"

namespace accelcal::cli {

namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void addFolder(const fs::path& folder, bool recursive, std::vector<std::string>& out) {
    std::vector<std::string> found;
    std::error_code ec;
    auto add = [&](const fs::directory_entry& e) {
        if (e.is_regular_file(ec) && looksLikeRecording(e.path().filename().string())) found.push_back(e.path().string());
    };
    if (recursive) {
        for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
             !ec && it != end; it.increment(ec))
            add(*it);
    } else {
        for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) add(*it);
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
}

void addArgument(const std::string& a, bool recursive, std::vector<std::string>& out) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) return addFolder(a, recursive, out);
    if (fs::exists(a, ec) || a.find_first_of("*?[") == std::string::npos) {
        out.push_back(a);
        return;
    }
    glob_t matches{};
    if (::glob(a.c_str(), 0, nullptr, &matches) == 0) {
        std::vector<std::string> found;
        for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
            const std::string p = matches.gl_pathv[i];
            if (fs::is_directory(p, ec)) addFolder(p, recursive, found);
            else if (looksLikeRecording(fs::path(p).filename().string())) found.push_back(p);
        }
        std::sort(found.begin(), found.end());
        out.insert(out.end(), found.begin(), found.end());
    } else {
        out.push_back(a);  // no match: the run says so
    }
    ::globfree(&matches);
}

}  // namespace

bool looksLikeRecording(const std::string& fileName) {
    std::string n = fileName;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
    if (endsWith(n, ".gz")) n.resize(n.size() - 3);
    if (endsWith(n, ".corrected.csv") || n.rfind("accelcal-", 0) == 0) return false;
    for (const char* ext : {".csv", ".cwa", ".bin", ".gt3x"})
        if (endsWith(n, ext)) return true;
    return false;
}

std::vector<std::string> expandInputs(const std::vector<std::string>& arguments, const std::vector<std::string>& listFiles,
                                      const InputOptions& options) {
    std::vector<std::string> out;
    for (const std::string& a : arguments) addArgument(a, options.recursive, out);
    for (const std::string& list : listFiles) {
        std::ifstream in(list);
        if (!in) throw UsageError("--list: cannot read " + list);
        std::string line;
        while (std::getline(in, line)) {
            while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
            std::size_t start = 0;
            while (start < line.size() && std::isspace(static_cast<unsigned char>(line[start]))) ++start;
            line.erase(0, start);
            if (!line.empty() && line[0] != '#') addArgument(line, options.recursive, out);
        }
    }
    return out;
}

}  // namespace accelcal::cli
