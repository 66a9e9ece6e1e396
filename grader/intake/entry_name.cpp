#include "intake/entry_name.hpp"

#include "base/utf8.hpp"

#include <cstdio>

namespace grader {
namespace {

// Code page 866 ("DOS Cyrillic"), bytes 0x80 to 0xFF, as Unicode: written out rather than asked of
// iconv, so that nothing depends on what the machine has installed.
constexpr char32_t cp866[128] = {
    // 0x80: А to Я
    0x0410, 0x0411, 0x0412, 0x0413, 0x0414, 0x0415, 0x0416, 0x0417, 0x0418, 0x0419, 0x041A, 0x041B, 0x041C,
    0x041D, 0x041E, 0x041F, 0x0420, 0x0421, 0x0422, 0x0423, 0x0424, 0x0425, 0x0426, 0x0427, 0x0428, 0x0429,
    0x042A, 0x042B, 0x042C, 0x042D, 0x042E, 0x042F,
    // 0xA0: а to п
    0x0430, 0x0431, 0x0432, 0x0433, 0x0434, 0x0435, 0x0436, 0x0437, 0x0438, 0x0439, 0x043A, 0x043B, 0x043C,
    0x043D, 0x043E, 0x043F,
    // 0xB0: box drawing, shades and blocks
    0x2591, 0x2592, 0x2593, 0x2502, 0x2524, 0x2561, 0x2562, 0x2556, 0x2555, 0x2563, 0x2551, 0x2557, 0x255D,
    0x255C, 0x255B, 0x2510, 0x2514, 0x2534, 0x252C, 0x251C, 0x2500, 0x253C, 0x255E, 0x255F, 0x255A, 0x2554,
    0x2569, 0x2566, 0x2560, 0x2550, 0x256C, 0x2567, 0x2568, 0x2564, 0x2565, 0x2559, 0x2558, 0x2552, 0x2553,
    0x256B, 0x256A, 0x2518, 0x250C, 0x2588, 0x2584, 0x258C, 0x2590, 0x2580,
    // 0xE0: р to я
    0x0440, 0x0441, 0x0442, 0x0443, 0x0444, 0x0445, 0x0446, 0x0447, 0x0448, 0x0449, 0x044A, 0x044B, 0x044C,
    0x044D, 0x044E, 0x044F,
    // 0xF0: Ё ё Є є Ї ї Ў ў ° ∙ · √ № ¤ ■ and a no-break space
    0x0401, 0x0451, 0x0404, 0x0454, 0x0407, 0x0457, 0x040E, 0x045E, 0x00B0, 0x2219, 0x00B7, 0x221A, 0x2116,
    0x00A4, 0x25A0, 0x00A0};

// The bytes past ASCII that a name in CP866 holds: the letters, and №. The rest (box drawing, the
// signs) say that the name is in another code page: CP437's accented letters or CP1251's capitals
// fall there.
bool cp866_letter(unsigned char b) {
    return (b >= 0x80 && b <= 0xAF) || (b >= 0xE0 && b <= 0xF7) || b == 0xFC;
}

// Tab and newline too: in a name they end a CSV row or a line of the progress.
bool unsafe(char32_t c) {
    return c == '\t' || c == '\n' || disruptive(c);
}

void escape(std::string& out, std::string_view bytes) {
    for (const unsigned char b : bytes) {
        char hex[4];
        std::snprintf(hex, sizeof hex, "%%%02X", b);
        out += hex;
    }
}

bool well_formed(std::string_view raw) {
    for (utf8_char c; !raw.empty(); raw.remove_prefix(c.length))
        if (!(c = next_utf8(raw)).valid) return false;
    return true;
}

} // namespace

std::string entry_name(std::string_view raw) {
    std::string out;
    if (well_formed(raw)) {
        for (utf8_char c; !raw.empty(); raw.remove_prefix(c.length)) {
            c = next_utf8(raw);
            if (unsafe(c.code))
                escape(out, raw.substr(0, c.length));
            else
                out.append(raw.substr(0, c.length));
        }
        return out;
    }
    bool cp866_text = true;
    for (const unsigned char b : raw) cp866_text &= b < 0x80 || cp866_letter(b);
    for (const unsigned char b : raw) {
        const char32_t c = b < 0x80 ? b : cp866_text ? cp866[b - 0x80] : 0;
        if (c == 0 || unsafe(c))
            escape(out, std::string_view(reinterpret_cast<const char*>(&b), 1));
        else
            append_utf8(out, c);
    }
    return out;
}

} // namespace grader
