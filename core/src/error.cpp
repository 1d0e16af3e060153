// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/error.h"

#include "accelcal/progress.h"

namespace accelcal {
namespace {
std::string fullMessage(const std::string& file, const std::string& where, const std::string& what,
                        const std::string& hint) {
    std::string m;
    if (!file.empty()) m += file + ": ";
    if (!where.empty()) m += where + ": ";
    m += what;
    if (!hint.empty()) m += " (" + hint + ")";
    return m;
}
}  // namespace

Error::Error(std::string file, std::string where, std::string what, std::string hint)
    : std::runtime_error(fullMessage(file, where, what, hint)),
      file_(std::move(file)),
      where_(std::move(where)),
      what_(std::move(what)),
      hint_(std::move(hint)) {}

void Progress::checkCancel() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace accelcal
