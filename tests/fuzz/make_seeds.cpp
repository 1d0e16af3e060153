// SPDX-License-Identifier: GPL-3.0-or-later
// Seeds for the fuzz targets, made from the real recordings in ../shared/data (never
// copied into the repository): the head of each file, small enough that libFuzzer runs
// thousands of inputs a second. A .gt3x is a zip, so its head is not one: the seed is a
// new zip holding every entry, all but info.txt cut short, stored uncompressed so that
// mutations reach the record parser rather than only the deflate checksum.
//   accelcal-fuzz-seeds SHARED_DIR OUT_DIR
#include <zip.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kHeadBytes = 6 * 1024;     // cwa: header + 9 blocks; text: ~100 lines
constexpr std::size_t kGt3xLogBytes = 4 * 1024;  // a few hundred records

std::string readHead(const fs::path& path, std::size_t count) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(count, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(count));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
}

void write(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool shortGt3x(const fs::path& from, const fs::path& to) {
    int error = 0;
    zip_t* in = zip_open(from.c_str(), ZIP_RDONLY, &error);
    if (!in) return false;
    std::map<std::string, std::string> entries;
    for (zip_int64_t i = 0; i < zip_get_num_entries(in, 0); ++i) {
        zip_stat_t st;
        if (zip_stat_index(in, i, 0, &st) != 0) continue;
        zip_file_t* f = zip_fopen_index(in, i, 0);
        if (!f) continue;
        const bool cut = std::string(st.name) != "info.txt";  // the logs, and anything large
        std::string bytes(cut ? std::min<zip_uint64_t>(st.size, kGt3xLogBytes) : st.size, '\0');
        const zip_int64_t n = zip_fread(f, bytes.data(), bytes.size());
        zip_fclose(f);
        bytes.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        entries[st.name] = bytes;
    }
    zip_close(in);
    zip_t* out = zip_open(to.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (!out) return false;
    std::vector<std::string> keep;  // zip_source_buffer does not copy
    keep.reserve(entries.size());
    for (const auto& [name, bytes] : entries) {
        keep.push_back(bytes);
        zip_source_t* source = zip_source_buffer(out, keep.back().data(), keep.back().size(), 0);
        const zip_int64_t index = zip_file_add(out, name.c_str(), source, ZIP_FL_OVERWRITE);
        if (index < 0) {
            zip_source_free(source);
            continue;
        }
        zip_set_file_compression(out, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0);
    }
    return zip_close(out) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: accelcal-fuzz-seeds SHARED_DIR OUT_DIR\n");
        return 2;
    }
    const fs::path data = fs::path(argv[1]) / "data", out = argv[2];
    // Which seeds each target starts from: its own format's files (detect: all of them).
    const std::map<std::string, std::string> folderOf = {{"csv", "csv"},
                                                         {"cwa", "cwa"},
                                                         {"bin", "geneactiv"},
                                                         {"gt3x", "gt3x"},
                                                         {"actilife", "actigraph_csv"}};
    std::size_t made = 0;
    for (const auto& [target, folder] : folderOf) {
        fs::create_directories(out / target);
        fs::create_directories(out / "detect");
        if (!fs::is_directory(data / folder)) continue;
        for (const auto& entry : fs::directory_iterator(data / folder)) {
            const fs::path name = entry.path().filename();
            const fs::path seed = out / target / name;
            if (target == "gt3x") {
                if (!shortGt3x(entry.path(), seed)) continue;
            } else {
                write(seed, readHead(entry.path(), kHeadBytes));
            }
            fs::copy_file(seed, out / "detect" / name, fs::copy_options::overwrite_existing);
            made += 1;
        }
    }
    if (made ==
        0) {  // like the tests that need ../shared, go on without: fuzzing starts from nothing
        std::printf("no recordings in %s: the fuzz targets start without seeds\n", data.c_str());
        return 0;
    }
    std::printf("made %zu seeds in %s\n", made, out.c_str());
    return 0;
}
