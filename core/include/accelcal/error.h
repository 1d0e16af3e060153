// SPDX-License-Identifier: GPL-3.0-or-later
// The one error type of accelcal: what went wrong, in which file, where in it, and
// what the user can do about it. The CLI prints it as one line; the GUI shows it in a
// dialog. Code never prints and carries on: it throws an Error.
#pragma once

#include <stdexcept>
#include <string>

namespace accelcal {

class Error : public std::runtime_error {
public:
    /// file: the file concerned ("" when none); where: a place in it ("line 12",
    /// "block 3"; "" when the whole file); what: the problem; hint: what to do ("" if none).
    Error(std::string file, std::string where, std::string what, std::string hint = {});

    const std::string& file() const { return file_; }
    const std::string& where() const { return where_; }
    const std::string& problem() const { return what_; }
    const std::string& hint() const { return hint_; }

private:
    std::string file_, where_, what_, hint_;
};

/// Thrown by long work when the caller's cancel flag was raised.
class Cancelled : public std::exception {
public:
    const char* what() const noexcept override { return "cancelled"; }
};

}  // namespace accelcal
