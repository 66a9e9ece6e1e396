#pragma once
// Text that goes into a report comes partly from the student (their program's output, names from
// their files): it can hold any bytes. These turn it, and the points, into text that every writer
// can embed without breaking its format or the terminal that shows it.

#include <cstddef>
#include <string>
#include <string_view>

namespace grader::display {

// One decoded character. An ill-formed sequence gives U+FFFD and the length of its maximal subpart
// (Unicode 15, section 3.9), so one bad byte never swallows the good characters after it.
struct utf8_char {
    char32_t code = 0;
    std::size_t length = 0; // bytes consumed; at least 1 unless the input is empty
    bool valid = false;
};

utf8_char next_utf8(std::string_view text);

// `c` (a Unicode scalar value) appended to `out` in UTF-8.
void append_utf8(std::string& out, char32_t c);

// Characters that, shown as they are, would move the cursor, recolour the terminal, end an XML
// document's validity or reorder the text around them: control characters but tab and newline,
// U+FFFE/U+FFFF, bidirectional overrides.
bool disruptive(char32_t c);

// Well-formed UTF-8: every ill-formed sequence becomes U+FFFD; nothing else changes.
std::string valid_utf8(std::string_view text);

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
