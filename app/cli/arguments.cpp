// SPDX-License-Identifier: GPL-3.0-or-later
#include "arguments.h"

#include <array>
#include <charconv>
#include <cmath>

namespace accelcal::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() > 2 && a.rfind("--", 0) == 0) {
            std::string name = a.substr(2), value;
            const std::size_t eq = name.find('=');
            const bool inlineValue = eq != std::string::npos;
            if (inlineValue) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            if (valued.count(name)) {
                if (!inlineValue) {
                    if (i + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
                    value = args[++i];
                }
                values_[name] = value;
            } else if (flags.count(name) && !inlineValue) {
                flags_.insert(name);
            } else {
                throw UsageError("unknown option --" + name);
            }
        } else {
            positional_.push_back(a);
        }
    }
}

bool Arguments::has(const std::string& name) const {
    return flags_.count(name) || values_.count(name);
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

namespace {
double parseNumber(const std::string& name, const std::string& text) {
    double v = 0;
    const char* end = text.data() + text.size();
    auto r = std::from_chars(text.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
        throw UsageError("--" + name + " needs a number, not '" + text + "'");
    return v;
}
}  // namespace

double Arguments::number(const std::string& name, double fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : parseNumber(name, it->second);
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
    std::array<double, 3> out{};
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = it->second.find(',', start);
        if ((k < 2) == (comma == std::string::npos))
            throw UsageError("--" + name + " needs three numbers separated by commas");
        out[k] = parseNumber(name, it->second.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

}  // namespace accelcal::cli
