#pragma once
// The one exception every layer throws when the grader cannot go on (the exit code 3 of main.cpp).

#include <stdexcept>

namespace grader {

// The grader cannot run at all: bad arguments, missing files, a broken config or build.
struct grader_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace grader
