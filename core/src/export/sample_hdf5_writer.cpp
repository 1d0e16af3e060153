// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_hdf5_writer.h"

#include <hdf5.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/version.h"
#include "correction_terms.h"

namespace accelcal {
namespace {

// Samples per HDF5 chunk of each dataset: 256-512 KiB, within the library's default
// chunk cache (1 MiB per dataset), so each chunk is written once, whole.
constexpr hsize_t kChunkSamples = 1 << 16;

// Every call into the library holds this: Debian's build is thread-safe (one lock of its
// own), another build may not be, and two batch jobs may write at once.
std::mutex& libraryLock() {
    static std::mutex lock;
    return lock;
}

// The innermost message of the library's error stack (where the failure was found,
// e.g. the system's "No space left on device"), for the error accelcal shows.
std::string libraryReason() {
    std::string reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
            if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
            return 0;
        },
        &reason);
    H5Eclear2(H5E_DEFAULT);
    return reason.empty() ? "the HDF5 library failed" : reason;
}

// A library object, closed with its own function when it goes.
class Handle {
public:
    Handle() = default;
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
    Handle& operator=(Handle&& o) noexcept {
        std::swap(id_, o.id_);
        std::swap(close_, o.close_);
        return *this;
    }
    ~Handle() { reset(); }
    herr_t reset() {
        const herr_t status = id_ >= 0 ? close_(id_) : 0;
        id_ = H5I_INVALID_HID;
        return status;
    }
    hid_t id() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_ = H5I_INVALID_HID;
    herr_t (*close_)(hid_t) = nullptr;
};

}  // namespace

struct SampleHdf5Writer::File {
    OutputFile out;  // the temporary file the library writes, renamed at commit
    Handle file;
    struct Column {
        const char* name;
        hid_t fileType, memoryType;
        const char* units;
        Handle dataset;
    };
    std::vector<Column> columns;
    std::vector<float> values[4];  // x, y, z, temperature of one chunk, as written

    explicit File(const std::string& path) : out(path) {}

    void check(bool ok, const std::string& what) const {
        if (!ok)
            throw Error(out.path(), "", "writing HDF5 failed (" + what + "): " + libraryReason(),
                        "nothing was written; free some space or choose another folder");
    }
    void attribute(hid_t object, const char* name, const std::string& text) const {
        const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        // Its size counts the terminating NUL, as NULLTERM promises readers.
        check(type.valid() && H5Tset_size(type.id(), text.size() + 1) >= 0 &&
                  H5Tset_strpad(type.id(), H5T_STR_NULLTERM) >= 0,
              "a text type");
        const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        const Handle a(H5Acreate2(object, name, type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose);
        check(a.valid() && H5Awrite(a.id(), type.id(), text.c_str()) >= 0,
              std::string("the attribute ") + name);
    }
    void create(Column& c) const {
        const hsize_t none = 0, unlimited = H5S_UNLIMITED;
        const Handle space(H5Screate_simple(1, &none, &unlimited), H5Sclose);
        const Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        check(space.valid() && properties.valid() &&
                  H5Pset_chunk(properties.id(), 1, &kChunkSamples) >= 0,
              "the layout of " + std::string(c.name));
        c.dataset = Handle(H5Dcreate2(file.id(), c.name, c.fileType, space.id(), H5P_DEFAULT,
                                      properties.id(), H5P_DEFAULT),
                           H5Dclose);
        check(c.dataset.valid(), std::string("the dataset ") + c.name);
        attribute(c.dataset.id(), "units", c.units);
    }
    void append(Column& c, hsize_t at, hsize_t count, const void* data) const {
        const hsize_t size = at + count;
        check(H5Dset_extent(c.dataset.id(), &size) >= 0, std::string("extending ") + c.name);
        const Handle fileSpace(H5Dget_space(c.dataset.id()), H5Sclose);
        const Handle memorySpace(H5Screate_simple(1, &count, nullptr), H5Sclose);
        check(fileSpace.valid() && memorySpace.valid() &&
                  H5Sselect_hyperslab(fileSpace.id(), H5S_SELECT_SET, &at, nullptr, &count,
                                      nullptr) >= 0 &&
                  H5Dwrite(c.dataset.id(), c.memoryType, memorySpace.id(), fileSpace.id(),
                           H5P_DEFAULT, data) >= 0,
              std::string("writing ") + c.name);
    }
};

SampleHdf5Writer::SampleHdf5Writer(const std::string& path, const RecordingInfo& info)
    : file_(std::make_unique<File>(path)) {
    const std::lock_guard<std::mutex> lock(libraryLock());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
    File& f = *file_;
    f.file =
        Handle(H5Fcreate(f.out.temporaryPath().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
               H5Fclose);
    f.check(f.file.valid(), "creating the file");
    f.attribute(f.file.id(), "software", std::string("accelcal ") + ACCELCAL_VERSION);
    f.columns.push_back({"time",
                         H5T_IEEE_F64LE,
                         H5T_NATIVE_DOUBLE,
                         "s since 1970-01-01T00:00:00 on the recording's clock",
                         {}});
    for (const char* axis : {"x", "y", "z"})
        f.columns.push_back({axis, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, "g", {}});
    if (info.hasTemperature)
        f.columns.push_back({"temperature", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, "degC", {}});
    for (File::Column& c : f.columns)
        f.create(c);
}

SampleHdf5Writer::~SampleHdf5Writer() {
    const std::lock_guard<std::mutex> lock(libraryLock());
    for (File::Column& c : file_->columns)
        c.dataset.reset();
    file_->file.reset();  // before the temporary file is removed
}

void SampleHdf5Writer::write(const SampleChunk& chunk, const Coefficients& coefficients) {
    File& f = *file_;
    const CorrectionTerms terms(chunk, coefficients);
    const std::size_t n = chunk.size();
    if (n == 0) return;
    for (auto& v : f.values)
        v.resize(n);
    double g[3];
    for (std::size_t i = 0; i < n; ++i) {
        terms.correct(chunk, i, g);
        for (int a = 0; a < 3; ++a)
            f.values[a][i] = static_cast<float>(g[a]);
        f.values[3][i] = chunk.temperatureC.empty() ? std::nanf("") : chunk.temperatureC[i];
    }
    const std::lock_guard<std::mutex> lock(libraryLock());
    f.append(f.columns[0], samples_, n, chunk.timeS.data());
    for (std::size_t k = 1; k < f.columns.size(); ++k)
        f.append(f.columns[k], samples_, n, f.values[k - 1].data());
    samples_ += n;
}

void SampleHdf5Writer::commit() {
    File& f = *file_;
    {
        const std::lock_guard<std::mutex> lock(libraryLock());
        for (File::Column& c : f.columns)
            f.check(c.dataset.reset() >= 0, "closing a dataset");
        f.check(f.file.reset() >= 0, "closing the file");  // writes what it still held
    }
    bytes_ = std::filesystem::file_size(f.out.temporaryPath());
    f.out.commit();  // syncs what the library wrote, then renames it into place
}

}  // namespace accelcal
