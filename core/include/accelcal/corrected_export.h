// SPDX-License-Identifier: GPL-3.0-or-later
// The corrected recording: every sample read, the coefficients applied, written in the
// form its name asks for. ".npy" is a NumPy structured array (sample_npy_writer.h),
// ".h5" or ".hdf5" an HDF5 file of one dataset per column (sample_hdf5_writer.h); any
// other name is CSV in the input's own time form (sample_csv_writer.h), compressed
// when it ends in ".gz". Streaming: memory stays flat for a week at 100 Hz.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "accelcal/coefficients.h"
#include "accelcal/progress.h"
#include "accelcal/recording.h"

namespace accelcal {

enum class CorrectedFormat { Csv, CsvGzip, Npy, Hdf5 };
inline constexpr CorrectedFormat kCorrectedFormats[] = {
    CorrectedFormat::Csv, CorrectedFormat::CsvGzip, CorrectedFormat::Npy, CorrectedFormat::Hdf5};

/// The form a corrected file of this name is written in.
CorrectedFormat correctedFormatOf(std::string_view path);
/// ".corrected.csv", ".corrected.csv.gz", ".corrected.npy" or ".corrected.h5": the end of the name
/// the command line gives a corrected file.
std::string correctedSuffix(CorrectedFormat format);

struct CorrectedExport {
    std::string path;
    std::uint64_t samples = 0;
    std::uint64_t bytes = 0;  // of the file, before any compression
};

/// Reads every sample of reader, applies coefficients and writes the file at path in the
/// format its name asks for; CSV is formatted on `threads` threads (0: one per core
/// this process may use), and with more than one the input is read ahead on its own.
/// Throws Error (reading or writing) or Cancelled; either way nothing is left at path.
CorrectedExport writeCorrected(SampleReader& reader, const Coefficients& coefficients,
                               const std::string& path, const Progress& progress = {},
                               int threads = 0);

}  // namespace accelcal
