// SPDX-License-Identifier: GPL-3.0-or-later
#include "python_options.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "accelcal/calibration.h"
#include "accelcal/error.h"
#include "accelcal/exclusions.h"
#include "accelcal/option_table.h"
#include "accelcal/read_option_text.h"

namespace py = pybind11;

namespace accelcal::python {

namespace {

const std::vector<std::string> kReadNames = {"units",     "columns",         "rate",
                                             "delimiter", "fill_idle_sleep", "threads"};
const std::vector<std::string> kFlagNames = {"temperature", "keep_repeated", "ggir_windows",
                                             "any_device"};
const std::vector<std::string> kTextNames = {"method", "exclude", "coefficients", "pool"};

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

[[noreturn]] void refuse(const std::string& problem, const std::string& hint = {}) {
    throw Error("", "options", problem, hint);
}

template <typename T>
T valueOf(const std::string& name, const py::handle& value, const char* what) {
    // True or False only: a bool would take "no" or 0.5 as True.
    if constexpr (std::is_same_v<T, bool>)
        if (!PyBool_Check(value.ptr())) refuse(name + " needs True or False");
    try {
        return value.cast<T>();
    } catch (const py::cast_error&) {
        refuse(name + " needs " + what + ", not " +
               std::string(py::str(py::type::of(value).attr("__name__"))));
    }
}

// A read option's text form parsed by the core, its message naming the keyword.
template <typename Parse>
auto parsed(const std::string& name, const std::string& text, Parse parse) {
    try {
        return parse(text);
    } catch (const Error& e) {
        refuse(name + ": " + e.problem());
    }
}

// columns={"time": 1, "x": 2, ...} or "time=1,x=2,...": positions from 1, or "none".
CsvColumns columnsFrom(const py::handle& value) {
    if (!py::isinstance<py::dict>(value))
        return parsed("columns", valueOf<std::string>("columns", value, "a dict or a text"),
                      parseCsvColumns);
    std::string text;
    for (const auto& [key, position] : value.cast<py::dict>())
        text += (text.empty() ? "" : ",") + std::string(py::str(key)) + "=" +
                std::string(py::str(position));
    return parsed("columns", text, parseCsvColumns);
}

bool setReadOption(ReadOptions& o, const std::string& name, const py::handle& value) {
    if (name == "units")
        o.units = parsed(name, valueOf<std::string>(name, value, "a text"), parseUnits);
    else if (name == "columns")
        o.columns = columnsFrom(value);
    else if (name == "rate")
        o.rateHz = valueOf<double>(name, value, "a number");
    else if (name == "delimiter")
        o.delimiter = parsed(name, valueOf<std::string>(name, value, "a text"), parseDelimiter);
    else if (name == "fill_idle_sleep")
        o.fillIdleSleep = valueOf<bool>(name, value, "True or False");
    else if (name == "threads")
        o.threads = valueOf<int>(name, value, "a whole number");
    else
        return false;
    if (name == "threads" && o.threads < 0)
        refuse("threads needs 1 or more, or 0 for one per core");
    if (name == "rate" && !(o.rateHz > 0)) refuse("rate needs a positive number of Hz");
    return true;
}

}  // namespace

std::string pythonName(std::string_view optionName) {
    std::string name(optionName);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

const std::vector<std::string>& readOptionNames() {
    return kReadNames;
}

const std::vector<std::string>& calibrateOptionNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> all;
        for (const NumberOption& n : numberOptions())
            all.push_back(pythonName(n.name));
        for (const auto* group : {&kFlagNames, &kTextNames, &kReadNames})
            all.insert(all.end(), group->begin(), group->end());
        return all;
    }();
    return names;
}

ReadOptions readOptionsFrom(const py::dict& kwargs) {
    ReadOptions o;
    for (const auto& [key, value] : kwargs) {
        const std::string name = py::str(key);
        if (!setReadOption(o, name, value))
            refuse("read() takes no option " + name, "it takes " + joined(kReadNames));
    }
    return o;
}

PipelineOptions pipelineOptionsFrom(const py::dict& kwargs) {
    PipelineOptions o;
    for (const auto& [key, value] : kwargs) {
        const std::string name = py::str(key);
        if (setReadOption(o.read, name, value)) continue;
        const auto& numbers = numberOptions();
        if (const auto n =
                std::find_if(numbers.begin(), numbers.end(),
                             [&](const NumberOption& n) { return pythonName(n.name) == name; });
            n != numbers.end()) {
            const double v = valueOf<double>(name, value, "a number");
            // Checked before setting: a count's setter drops the fraction.
            if (n->decimals == 0 && std::isfinite(v) && v != std::floor(v))
                refuse(name + " needs a whole number, not " + n->format(v));
            n->set(o, v);
        } else if (name == "temperature") {
            o.calibration.useTemperature = valueOf<bool>(name, value, "True or False");
        } else if (name == "keep_repeated") {
            o.stillness.dropRepeated = !valueOf<bool>(name, value, "True or False");
        } else if (name == "ggir_windows") {
            o.stillness.ggirWindows = valueOf<bool>(name, value, "True or False");
        } else if (name == "any_device") {
            o.anyDevice = valueOf<bool>(name, value, "True or False");
        } else if (name == "method") {
            try {
                o.calibration.method = parseMethod(valueOf<std::string>(name, value, "a text"));
            } catch (const Error& e) {
                refuse("method: " + e.problem(), e.hint());
            }
        } else if (name == "exclude") {
            o.stillness.exclusions = readExclusions(valueOf<std::string>(name, value, "a path"));
        } else if (name == "coefficients") {
            o.coefficientsFile = valueOf<std::string>(name, value, "a path");
        } else if (name == "pool") {
            if (py::isinstance<py::str>(value))
                o.poolTables = {value.cast<std::string>()};
            else
                o.poolTables = valueOf<std::vector<std::string>>(name, value, "a list of paths");
        } else {
            refuse("calibrate() takes no option " + name,
                   "it takes " + joined(calibrateOptionNames()));
        }
    }
    validate(o);
    return o;
}

}  // namespace accelcal::python
