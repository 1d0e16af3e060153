// SPDX-License-Identifier: GPL-3.0-or-later
#include "arguments.h"

#include <array>
#include <charconv>
#include <cmath>

namespace accelcal::cli {

Arguments::Arguments(const std::vector<std::string>& args, const ArgumentSpec& spec) {
    auto take = [&](const std::string& name, const std::string& value) {
        std::vector<std::string>& values = values_[name];
        if (!values.empty() && !spec.repeatable.count(name))
            throw UsageError("--" + name + " given twice ('" + values.front() + "' and '" + value +
                             "'): give it once");
        values.push_back(value);
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--") {  // the rest are files, whatever they look like
            positional_.insert(positional_.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                               args.end());
            break;
        }
        std::string name, value;
        bool inlineValue = false;
        if (a.size() > 2 && a.rfind("--", 0) == 0) {
            name = a.substr(2);
            const std::size_t eq = name.find('=');
            inlineValue = eq != std::string::npos;
            if (inlineValue) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
        } else if (a.size() >= 2 && a[0] == '-' && a[1] != '-' && a != "-") {
            const auto it = spec.shorts.find(a[1]);
            if (it == spec.shorts.end()) throw UsageError("unknown option " + a.substr(0, 2));
            name = it->second;
            inlineValue = a.size() > 2;  // -ofolder
            if (inlineValue) value = a.substr(2);
        } else {
            positional_.push_back(a);
            continue;
        }
        if (spec.valued.count(name)) {
            if (!inlineValue) {
                if (i + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
                value = args[++i];
            }
            take(name, value);
        } else if (spec.flags.count(name) && !inlineValue) {
            flags_.insert(name);
        } else if (spec.flags.count(name)) {
            throw UsageError("--" + name + " takes no value");
        } else {
            throw UsageError("unknown option --" + name);
        }
    }
}

bool Arguments::has(const std::string& name) const {
    return flags_.count(name) || values_.count(name);
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second.front();
}

std::vector<std::string> Arguments::all(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double parseNumber(const std::string& name, const std::string& text) {
    double v = 0;
    const char* end = text.data() + text.size();
    auto r = std::from_chars(text.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
        throw UsageError("--" + name + " needs a number, not '" + text + "'");
    return v;
}

double Arguments::number(const std::string& name, double fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : parseNumber(name, it->second.front());
}

double Arguments::positiveNumber(const std::string& name, double fallback) const {
    const double v = number(name, fallback);
    if (!(v > 0)) throw UsageError("--" + name + " must be positive");
    return v;
}

long long Arguments::integer(const std::string& name, long long fallback) const {
    const double v = number(name, static_cast<double>(fallback));
    if (v != std::floor(v)) throw UsageError("--" + name + " needs a whole number");
    return static_cast<long long>(v);
}

std::array<double, 3> Arguments::triple(const std::string& name,
                                        const std::array<double, 3>& fallback) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    const std::string& value = it->second.front();
    std::array<double, 3> out{};
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = value.find(',', start);
        if ((k < 2) == (comma == std::string::npos))
            throw UsageError("--" + name + " needs three numbers separated by commas");
        out[k] = parseNumber(name, value.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

}  // namespace accelcal::cli
