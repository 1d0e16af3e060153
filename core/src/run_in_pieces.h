// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a job cut in pieces at once: piece 0 on the calling thread, each other piece on a
// thread of its own, for the readers and writers that split a chunk (csv_reader.cpp,
// sample_csv_writer.cpp). The caller joins the pieces' results in order, so what comes
// out does not depend on the number of pieces.
#pragma once

#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace accelcal {

/// Calls work(k) for every k in [0, pieces) and waits for all of them. An exception
/// (out of memory: the pieces report their own errors in their results) is rethrown
/// after every piece has stopped, the earliest piece's first.
template <class Work>
void runInPieces(std::size_t pieces, const Work& work) {
    if (pieces <= 1) {
        if (pieces == 1) work(std::size_t{0});
        return;
    }
    std::vector<std::exception_ptr> failures(pieces);
    auto guarded = [&](std::size_t k) {
        try {
            work(k);
        } catch (...) {
            failures[k] = std::current_exception();
        }
    };
    {
        std::vector<std::thread> helpers;
        helpers.reserve(pieces - 1);
        try {
            for (std::size_t k = 1; k < pieces; ++k)
                helpers.emplace_back(guarded, k);
        } catch (...) {  // no thread to be had: the rest on this one
            for (std::size_t k = helpers.size() + 1; k < pieces; ++k)
                guarded(k);
        }
        guarded(0);
        for (std::thread& h : helpers)
            h.join();
    }
    for (const std::exception_ptr& f : failures)
        if (f) std::rethrow_exception(f);
}

}  // namespace accelcal
