#pragma once
// The time now on this machine's clock, as strftime writes it with `format`.

#include <ctime>
#include <string>

namespace grader {

inline std::string local_time(const char* format) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[128];
    return std::strftime(text, sizeof text, format, &local) > 0 ? text : "";
}

} // namespace grader
