// SPDX-License-Identifier: GPL-3.0-or-later
// A small command-line parser: "--name value" options and positional arguments, with
// errors that say which option was wrong and why.
#pragma once

#include <array>
#include <map>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

namespace accelcal::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Arguments {
public:
    /// valued: options that take a value; flags: options that do not.
    Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
              const std::set<std::string>& flags);

    bool has(const std::string& name) const;
    std::string text(const std::string& name, const std::string& fallback) const;
    double number(const std::string& name, double fallback) const;
    double positiveNumber(const std::string& name, double fallback) const;
    long long integer(const std::string& name, long long fallback) const;
    /// "a,b,c" as three numbers.
    std::array<double, 3> triple(const std::string& name, const std::array<double, 3>& fallback) const;
    const std::vector<std::string>& positional() const { return positional_; }

private:
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positional_;
};

}  // namespace accelcal::cli
