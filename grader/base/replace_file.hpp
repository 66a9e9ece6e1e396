#pragma once
// Files that must be read whole or not at all: the reports and images (a run killed halfway must
// not leave a half-written report that looks complete) and the reference's cached replies.
// Header-only, so that the image plugin (images/frame_compare.cpp) writes its PNG files the same way.

#include "base/grader_error.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <unistd.h>

namespace grader {

// Where `file` is written before it is renamed into place: the same folder (a rename within one
// file system is atomic), a hidden name that ends unlike any final one, and unique to this process
// and call: ".report.json.partial-<pid>-<n>".
inline std::filesystem::path partial_name(const std::filesystem::path& file) {
    static std::atomic<unsigned> next{0};
    return file.parent_path() / ("." + file.filename().string() + ".partial-" + std::to_string(::getpid()) +
                                 "-" + std::to_string(next++));
}

// Calls write(temporary), which makes the file under that name and throws when it cannot, then
// renames it to `file`: a reader, or whatever a killed run leaves behind, sees the old file whole or
// the new one whole, never part of one. On an error the temporary is removed and the error passed
// on. (Not synced to disk: this is about runs that are killed, not about power failures.)
template <class Write> void replace_file(const std::filesystem::path& file, Write&& write) {
    const std::filesystem::path temporary = partial_name(file);
    std::error_code error;
    try {
        write(temporary);
        std::filesystem::rename(temporary, file, error);
        if (error) throw grader_error(file.string() + ": cannot write: " + error.message());
    } catch (...) {
        std::filesystem::remove(temporary, error);
        throw;
    }
}

// The whole content of `file`: empty when it cannot be read (the callers say what that means).
inline std::string read_whole_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// replace_file with `text` as the whole content; throws grader_error naming the file.
inline void write_file(const std::filesystem::path& file, const std::string& text) {
    replace_file(file, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.close(); // flushed here, so that an error shows before the rename
        if (!out) throw grader_error(file.string() + ": cannot write: " + std::strerror(errno));
    });
}

} // namespace grader
