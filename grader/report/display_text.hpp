#pragma once
// Text that goes into a report comes partly from the student (their program's output, names from
// their files): it can hold any bytes. These turn it, and the points, into text that every writer
// can embed without breaking its format or the terminal that shows it.

#include "base/utf8.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace grader::display {

// The UTF-8 primitives of base/utf8.hpp, under the names the writers use.
using grader::append_utf8;
using grader::disruptive;
using grader::next_utf8;
using grader::utf8_char;
using grader::valid_utf8;

// valid_utf8, and also without the characters that change how the rest is shown: control characters
// (terminal escapes, XML 1.0's forbidden ones), U+FFFE/U+FFFF and bidirectional overrides become
// U+FFFD. Line ends become "\n"; newlines and tabs stay.
std::string printable_text(std::string_view text);

// printable_text on one line: each run of whitespace, newlines included, becomes one space.
std::string one_line(std::string_view text);

enum class markup_context { text, attribute };

// printable_text, escaped for XML or HTML: & < > " ' as references (&#39;, which both know). In an
// attribute, newlines and tabs are written as references, because a parser turns the literal
// characters into spaces. printable_text has already removed what XML 1.0 forbids.
std::string markup_escape(std::string_view raw, markup_context where = markup_context::text);

// Points for people: at most two decimals, no trailing zeros ("20", "12.5", "33.33").
std::string format_points(double points);

// "12.5/20"
std::string format_score(double points, double max_points);

} // namespace grader::display
