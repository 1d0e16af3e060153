// SPDX-License-Identifier: GPL-3.0-or-later
// The compiled part of the Python module accelcal (accelcal/__init__.py gives it its
// shape and its documentation): a recording read into numpy arrays, a file or arrays
// calibrated into the JSON result accelcal-cli writes, coefficients applied, and the
// option table. Reading and fitting run without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>

#include "accelcal/coefficient_files.h"
#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/option_table.h"
#include "accelcal/personal_metadata.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/version.h"
#include "array_samples.h"
#include "python_options.h"
#include "python_progress.h"

namespace py = pybind11;
using namespace accelcal;
using namespace accelcal::python;

namespace {

// numpy takes the vector over: no copy, freed when the last array over it goes.
template <typename T>
py::array_t<T> arrayOwning(std::vector<T>&& values) {
    auto* owned = new std::vector<T>(std::move(values));
    py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(static_cast<py::ssize_t>(owned->size()), owned->data(), owner);
}

template <typename T>
using InputArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

py::dict infoDict(const RecordingInfo& info, bool keepPersonalMetadata) {
    py::dict d;
    d["path"] = info.path;
    d["format"] = info.format;
    d["device"] = info.device;
    d["serial"] = info.serial;
    d["sample_rate_hz"] = info.nominalRateHz;
    d["header_rate_hz"] = std::isnan(info.headerRateHz) ? py::object(py::none())
                                                        : py::object(py::float_(info.headerRateHz));
    d["rate_source"] = info.rateSource;
    d["time_zone"] = info.timeZone;
    d["units"] = info.units;
    d["temperature_available"] = info.hasTemperature;
    d["metadata"] = metadataToWrite(info.metadata, keepPersonalMetadata);
    d["notes"] = info.notes;
    return d;
}

// What calibrate() hands to Python: the JSON result as accelcal-cli writes it, and the
// recording's row of the GGIR CSV, as its study table gives it.
py::dict resultOf(const FileCalibration& c, const std::optional<InputIdentity>& input,
                  bool keepPersonalMetadata) {
    ResultWriteOptions write;
    write.keepPersonalMetadata = keepPersonalMetadata;
    write.input = input;
    CoefficientRecord record = recordOf(
        c.result, std::filesystem::path(c.info.path).filename().string(), c.still.completeHours());
    record.serial = c.info.serial;
    py::dict d;
    d["json"] = resultToJson(c, write);
    d["ggir_csv"] = ggirCsvHeader() + ggirCsvRow(record);
    return d;
}

// The one exception type Python sees, with the Error's parts as attributes. A handle
// kept for the life of the process: an object would be released after the interpreter.
py::handle errorType;

void raiseError(const Error& e) {
    py::object error = errorType(e.what());
    error.attr("file") = e.file();
    error.attr("where") = e.where();
    error.attr("problem") = e.problem();
    error.attr("hint") = e.hint();
    PyErr_SetObject(errorType.ptr(), error.ptr());
}

// An error of the file's own without its name is given it, as accelcal-cli prints it.
template <typename Work>
auto namingFile(const std::string& path, Work work) {
    try {
        return work();
    } catch (const Error& e) {
        if (!e.file().empty()) throw;
        throw Error(path, e.where(), e.problem(), e.hint());
    }
}

// Runs work without the GIL; a Python error from the progress callback (Ctrl-C above
// all) is raised in place of the core's Cancelled.
template <typename Work>
auto withoutGil(ProgressBridge& bridge, Work work) {
    try {
        py::gil_scoped_release release;
        return work(bridge.progress());
    } catch (const Cancelled&) {
        bridge.rethrow();
        throw;
    }
}

py::tuple readFile(const std::string& path, const py::dict& options, const py::object& progress,
                   bool keepPersonalMetadata) {
    const ReadOptions read = readOptionsFrom(options);
    ProgressBridge bridge(progress);
    SampleColumns c = withoutGil(bridge, [&](const Progress& p) {
        return namingFile(path, [&] { return readColumns(path, read, p); });
    });
    py::object temperature = py::none();
    if (!c.temperatureC.empty()) temperature = arrayOwning(std::move(c.temperatureC));
    return py::make_tuple(arrayOwning(std::move(c.timeS)), arrayOwning(std::move(c.x)),
                          arrayOwning(std::move(c.y)), arrayOwning(std::move(c.z)), temperature,
                          c.info, infoDict(c.info, keepPersonalMetadata));
}

py::dict calibrateFilePath(const std::string& path, const py::dict& options,
                           const py::object& progress, bool keepPersonalMetadata) {
    const PipelineOptions o = pipelineOptionsFrom(options);
    ProgressBridge bridge(progress);
    return withoutGil(bridge, [&](const Progress& p) {
        // The identity before the read, as accelcal-cli takes it: the result names
        // the file as it was when calibrated.
        const InputIdentity identity = namingFile(path, [&] { return identifyInput(path); });
        FileCalibration c = namingFile(path, [&] { return calibrateFile(path, o, p); });
        py::gil_scoped_acquire gil;
        return resultOf(c, identity, keepPersonalMetadata);
    });
}

py::dict calibrateArrays(const RecordingInfo& info, const InputArray<double>& timeS,
                         const InputArray<float>& x, const InputArray<float>& y,
                         const InputArray<float>& z, const std::optional<InputArray<float>>& t,
                         const py::dict& options, const py::object& progress,
                         bool keepPersonalMetadata) {
    const py::ssize_t n = timeS.size();
    for (const auto* a : {&x, &y, &z})
        if (a->size() != n)
            throw Error(info.path, "", "x, y and z need as many samples as the times");
    if (t && t->size() != n)
        throw Error(info.path, "", "the temperature needs as many samples as the times");
    const PipelineOptions o = pipelineOptionsFrom(options);
    ProgressBridge bridge(progress);
    return withoutGil(bridge, [&](const Progress& p) {
        ArraySampleReader reader(info, timeS.data(), x.data(), y.data(), z.data(),
                                 t ? t->data() : nullptr, static_cast<std::size_t>(n));
        FileCalibration c = calibrateReader(reader, o, p);
        py::gil_scoped_acquire gil;
        return resultOf(c, std::nullopt, keepPersonalMetadata);
    });
}

Coefficients coefficientsFrom(const py::dict& applied) {
    Coefficients c;
    c.offsetG = applied["offset_g"].cast<std::array<double, 3>>();
    c.scale = applied["scale"].cast<std::array<double, 3>>();
    c.temperatureCoefficientGPerC =
        applied["temperature_coefficient_g_per_c"].cast<std::array<double, 3>>();
    const py::object tref = applied["reference_temperature_c"];
    c.referenceTemperatureC = tref.is_none() ? std::nan("") : tref.cast<double>();
    return c;
}

// The calibration applied as accelcal-cli's corrected export applies it, sample by sample.
py::tuple apply(const py::dict& applied, const InputArray<double>& x, const InputArray<double>& y,
                const InputArray<double>& z, const std::optional<InputArray<double>>& t) {
    const Coefficients c = coefficientsFrom(applied);
    const py::ssize_t n = x.size();
    if (y.size() != n || z.size() != n || (t && t->size() != n))
        throw Error("", "", "x, y, z (and the temperature) need as many samples each");
    if (c.usesTemperature() && !t)
        throw Error("", "", "these coefficients have temperature terms: pass the temperature");
    std::vector<double> out[3];
    {
        py::gil_scoped_release release;
        const double* in[3] = {x.data(), y.data(), z.data()};
        const double* temperature = t ? t->data() : nullptr;
        for (int axis = 0; axis < 3; ++axis) {
            out[axis].resize(static_cast<std::size_t>(n));
            for (py::ssize_t i = 0; i < n; ++i)
                out[axis][i] = c.apply(axis, in[axis][i], temperature ? temperature[i] : 0.0);
        }
    }
    return py::make_tuple(arrayOwning(std::move(out[0])), arrayOwning(std::move(out[1])),
                          arrayOwning(std::move(out[2])));
}

py::list numberOptionList() {
    py::list list;
    for (const NumberOption& n : numberOptions()) {
        py::dict d;
        d["name"] = pythonName(n.name);
        d["command_line"] = "--" + std::string(n.name);
        d["json_key"] = std::string(n.jsonKey);
        d["unit"] = std::string(n.unit);
        d["group"] = std::string(n.group);
        d["min"] = n.min;
        d["max"] = n.max;
        d["default"] = n.defaultValue();
        d["whole_number"] = n.decimals == 0;
        d["help"] = std::string(n.help);
        list.append(d);
    }
    return list;
}

}  // namespace

PYBIND11_MODULE(_accelcal, m) {
    m.doc() = "The compiled part of accelcal; use the module accelcal.";
    m.attr("__version__") = ACCELCAL_VERSION;
    errorType = py::object(py::module_::import("accelcal._error").attr("Error")).release();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            raiseError(e);
        } catch (const Cancelled&) {
            PyErr_SetString(PyExc_KeyboardInterrupt, "cancelled");
        }
    });

    py::class_<RecordingInfo>(m, "RecordingInfo",
                              "What a reader found: kept with the arrays, so that calibrating "
                              "them works as calibrating the file");
    m.def("read", &readFile, py::arg("path"), py::arg("options"), py::arg("progress"),
          py::arg("keep_personal_metadata"));
    m.def("calibrate_file", &calibrateFilePath, py::arg("path"), py::arg("options"),
          py::arg("progress"), py::arg("keep_personal_metadata"));
    m.def("calibrate_arrays", &calibrateArrays, py::arg("info"), py::arg("time_s"), py::arg("x"),
          py::arg("y"), py::arg("z"), py::arg("temperature"), py::arg("options"),
          py::arg("progress"), py::arg("keep_personal_metadata"));
    m.def(
        "info_for_arrays",
        [](const std::string& name, const InputArray<double>& timeS, bool hasTemperature,
           const std::string& timeZone) {
            const RecordingInfo info =
                infoForArrays(name, timeS.data(), static_cast<std::size_t>(timeS.size()),
                              hasTemperature, timeZone);
            return py::make_tuple(info, infoDict(info, false));
        },
        py::arg("name"), py::arg("time_s"), py::arg("has_temperature"), py::arg("time_zone"));
    m.def("apply", &apply, py::arg("applied"), py::arg("x"), py::arg("y"), py::arg("z"),
          py::arg("temperature"));
    m.def("number_options", &numberOptionList);
    m.def("read_option_names", &readOptionNames);
    m.def("calibrate_option_names", &calibrateOptionNames);
}
