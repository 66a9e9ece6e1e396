#include "report/display_text.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace grader::display {

namespace {

bool whitespace(char32_t c) {
    return c == ' ' || c == '\t' || c == '\n';
}

} // namespace

std::string printable_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    while (!text.empty()) {
        utf8_char c = next_utf8(text);
        if (c.code == '\r') { // CRLF and a lone CR both end a line
            c.code = '\n';
            if (text.size() > 1 && text[1] == '\n') c.length = 2;
        }
        append_utf8(out, disruptive(c.code) ? 0xFFFD : c.code);
        text.remove_prefix(c.length);
    }
    return out;
}

std::string one_line(std::string_view text) {
    const std::string clean = printable_text(text);
    std::string out;
    out.reserve(clean.size());
    bool pending_space = false;
    for (char ch : clean) {
        if (whitespace(static_cast<unsigned char>(ch))) {
            pending_space = !out.empty();
            continue;
        }
        if (pending_space) out += ' ';
        pending_space = false;
        out += ch;
    }
    return out;
}

std::string markup_escape(std::string_view raw, markup_context where) {
    const std::string clean = printable_text(raw);
    std::string out;
    out.reserve(clean.size());
    for (char ch : clean) {
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break; // also keeps "]]>" out of text
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        case '\n':
            out += where == markup_context::attribute ? "&#10;" : "\n";
            break;
        case '\t':
            out += where == markup_context::attribute ? "&#9;" : "\t";
            break;
        default:
            out += ch;
        }
    }
    return out;
}

std::string format_points(double points) {
    if (!std::isfinite(points)) return std::isnan(points) ? "nan" : (points > 0 ? "inf" : "-inf");
    // to_chars rather than printf: printf's decimal point follows the locale ("12,5").
    std::array<char, 512> buffer; // room for the 309 digits of the largest double
    const auto end =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), points, std::chars_format::fixed, 2).ptr;
    std::string text(buffer.data(), end);
    while (text.back() == '0') text.pop_back(); // two decimals always come with a point, so this stops at it
    if (text.back() == '.') text.pop_back();
    return text == "-0" ? "0" : text; // a tiny negative rounds to "-0", which reads as a penalty
}

std::string format_score(double points, double max_points) {
    return format_points(points) + "/" + format_points(max_points);
}

} // namespace grader::display
