#pragma once
// Zip files written byte by byte, for what libarchive's writer decides by itself: whether a name is
// marked as UTF-8 (general purpose bit 11, which Moodle's and Canvas's downloads set), names in
// another encoding without the mark (CP866, as Windows' own "compressed folder" writes them on a
// Russian system), and an entry whose checksum is wrong. Entries are stored, not compressed.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace test_support {

struct zip_item {
    std::string name; // the bytes of the name, as the zip holds them
    std::string data;
    bool utf8 = true;     // bit 11: the name is UTF-8
    bool bad_crc = false; // the checksum in both headers is off by one
};

inline std::uint32_t crc32(std::string_view data) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const unsigned char byte : data) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

inline std::string zip_bytes(const std::vector<zip_item>& items) {
    auto u16 = [](std::string& out, unsigned v) {
        out += static_cast<char>(v & 0xFF);
        out += static_cast<char>((v >> 8) & 0xFF);
    };
    auto u32 = [&](std::string& out, std::uint32_t v) {
        u16(out, v & 0xFFFF);
        u16(out, v >> 16);
    };
    constexpr unsigned dos_time = 12u << 11, dos_date = ((2024u - 1980u) << 9) | (3u << 5) | 15u;
    std::string out, central;
    for (const zip_item& item : items) {
        const std::uint32_t offset = static_cast<std::uint32_t>(out.size());
        const std::uint32_t crc = crc32(item.data) + (item.bad_crc ? 1u : 0u);
        const unsigned flags = item.utf8 ? 0x0800u : 0u;
        const auto size = static_cast<std::uint32_t>(item.data.size());
        const auto name_length = static_cast<unsigned>(item.name.size());
        u32(out, 0x04034B50u); // local file header
        u16(out, 20), u16(out, flags), u16(out, 0), u16(out, dos_time), u16(out, dos_date);
        u32(out, crc), u32(out, size), u32(out, size);
        u16(out, name_length), u16(out, 0);
        out += item.name + item.data;
        u32(central, 0x02014B50u); // its central directory record, made by MS-DOS (as Windows does)
        u16(central, 20), u16(central, 20), u16(central, flags), u16(central, 0);
        u16(central, dos_time), u16(central, dos_date);
        u32(central, crc), u32(central, size), u32(central, size);
        u16(central, name_length), u16(central, 0), u16(central, 0), u16(central, 0), u16(central, 0);
        u32(central, 0), u32(central, offset);
        central += item.name;
    }
    const auto count = static_cast<unsigned>(items.size());
    const auto central_offset = static_cast<std::uint32_t>(out.size());
    out += central;
    u32(out, 0x06054B50u); // end of central directory
    u16(out, 0), u16(out, 0), u16(out, count), u16(out, count);
    u32(out, static_cast<std::uint32_t>(central.size())), u32(out, central_offset), u16(out, 0);
    return out;
}

inline void write_zip(const std::filesystem::path& file, const std::vector<zip_item>& items) {
    std::ofstream(file, std::ios::binary) << zip_bytes(items);
}

} // namespace test_support
