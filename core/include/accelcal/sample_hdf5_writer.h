// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings written as HDF5: one 1-D dataset per column at the file's root, so that
// h5py, MATLAB's h5read, R's rhdf5 or hdf5r and Julia's HDF5.jl read each as an array:
//   time         float64  seconds since 1970-01-01 on the recording's clock, as accelcal
//                         holds it (the same clock as the .npy and the CSV)
//   x, y, z      float32  acceleration in g
//   temperature  float32  °C, NaN where the input had none (only when it has a column)
// Each dataset has a "units" attribute; the file's root has "software". Little-endian,
// chunked and extendible, uncompressed (written at disk speed). Nothing appears at the
// path until commit().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "accelcal/coefficients.h"
#include "accelcal/recording.h"

namespace accelcal {

class SampleHdf5Writer {
public:
    SampleHdf5Writer(const std::string& path, const RecordingInfo& info);
    ~SampleHdf5Writer();
    SampleHdf5Writer(const SampleHdf5Writer&) = delete;
    SampleHdf5Writer& operator=(const SampleHdf5Writer&) = delete;

    /// Appends the chunk with coefficients applied (identity writes the values as read).
    void write(const SampleChunk& chunk, const Coefficients& coefficients = {});
    void commit();

    std::uint64_t samples() const { return samples_; }
    std::uint64_t bytes() const { return bytes_; }  // of the file, once committed

private:
    struct File;
    std::unique_ptr<File> file_;
    std::uint64_t samples_ = 0, bytes_ = 0;
};

}  // namespace accelcal
