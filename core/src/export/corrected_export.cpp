// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/corrected_export.h"

#include <optional>

#include "../readers/read_ahead.h"
#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/readers.h"
#include "accelcal/sample_csv_writer.h"
#include "accelcal/sample_hdf5_writer.h"
#include "accelcal/sample_npy_writer.h"

namespace accelcal {
namespace {

template <class Writer>
void writeAll(SampleReader& reader, const Coefficients& coefficients, Writer& writer,
              const Progress& progress, int threads) {
    // Parsing the input and formatting the output each take about half the time: on two
    // cores they overlap. On one (--threads 1: a job given one core) the input is read
    // here. (The read-ahead's destructor stops its thread on an error.)
    std::optional<readers::ReadAheadReader> ahead;
    if (readThreads(threads) > 1) ahead.emplace(reader);
    SampleReader& input = ahead ? static_cast<SampleReader&>(*ahead) : reader;
    progress.update(0, "writing corrected data");
    SampleChunk chunk;
    while (input.read(chunk)) {
        writer.write(chunk, coefficients);
        progress.checkCancel();
        progress.update(input.fractionRead(), "writing corrected data");
    }
    writer.commit();
}

}  // namespace

CorrectedFormat correctedFormatOf(std::string_view path) {
    if (path.ends_with(".npy")) return CorrectedFormat::Npy;
    if (path.ends_with(".h5") || path.ends_with(".hdf5")) return CorrectedFormat::Hdf5;
    return OutputFile::wantsGzip(path) ? CorrectedFormat::CsvGzip : CorrectedFormat::Csv;
}

std::string correctedSuffix(CorrectedFormat format) {
    switch (format) {
        case CorrectedFormat::Csv:
            return ".corrected.csv";
        case CorrectedFormat::CsvGzip:
            return ".corrected.csv.gz";
        case CorrectedFormat::Npy:
            return ".corrected.npy";
        case CorrectedFormat::Hdf5:
            return ".corrected.h5";
    }
    return ".corrected.csv";
}

CorrectedExport writeCorrected(SampleReader& reader, const Coefficients& coefficients,
                               const std::string& path, const Progress& progress, int threads) {
    const RecordingInfo info = reader.info();
    if (coefficients.usesTemperature() && !info.hasTemperature)
        throw Error(
            path, "",
            "the coefficients have temperature terms, and " + info.path + " has no temperature",
            "use coefficients fitted without temperature");
    if (correctedFormatOf(path) == CorrectedFormat::Npy) {
        SampleNpyWriter writer(path, info);
        writeAll(reader, coefficients, writer, progress, threads);
        return {path, writer.samples(), writer.bytes()};
    }
    if (correctedFormatOf(path) == CorrectedFormat::Hdf5) {
        SampleHdf5Writer writer(path, info);
        writeAll(reader, coefficients, writer, progress, threads);
        return {path, writer.samples(), writer.bytes()};
    }
    SampleCsvWriter writer(path, info, correctedValueDecimals(info), threads);
    writeAll(reader, coefficients, writer, progress, threads);
    return {path, writer.samples(), writer.textBytes()};
}

}  // namespace accelcal
