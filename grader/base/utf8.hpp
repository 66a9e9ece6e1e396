#pragma once
// UTF-8 read and written by hand: what students put in their files and archives can hold any bytes,
// and every name and message the grader writes must be well-formed UTF-8 whatever the locale.

#include <cstddef>
#include <string>
#include <string_view>

namespace grader {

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

} // namespace grader
