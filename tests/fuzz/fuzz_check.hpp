#pragma once
// What the fuzz targets share. A target refuses an input only with the exceptions its function
// documents; anything else it throws escapes and aborts, which libFuzzer reports as a finding, as it
// does a crash, a sanitizer report or a leak. What a function accepts is checked with FUZZ_CHECK:
// a broken invariant prints itself and traps.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#define FUZZ_CHECK(condition) ((condition) ? void(0) : fuzz::check_failed(#condition, __FILE__, __LINE__))

namespace fuzz {

[[noreturn]] inline void check_failed(const char* condition, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: invariant broken: %s\n", file, line, condition);
    __builtin_trap();
}

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Every message names the file first: "<name>: ...", or for a key of the grader's config
// "<name>.<section>.<key>: ...".
inline bool names_file(const char* message, const std::string& name) {
    const std::string_view m(message);
    return m.starts_with(name + ": ") || m.starts_with(name + ".");
}

} // namespace fuzz
