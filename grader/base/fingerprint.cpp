#include "base/fingerprint.hpp"

#include <xxhash.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

namespace grader {

// Each piece is hashed on its own, seeded with the hash so far: "ab" + "c" differs from "a" + "bc".
fingerprint& fingerprint::add(std::string_view text) {
    hash_ = XXH3_64bits_withSeed(text.data(), text.size(), hash_);
    return *this;
}

fingerprint& fingerprint::add_file(const std::filesystem::path& file) {
    add(file.filename().string());
    std::ifstream in(file, std::ios::binary);
    if (!in) return *this;
    const std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(), XXH3_freeState);
    XXH3_64bits_reset_withSeed(state.get(), hash_);
    std::array<char, 1 << 16> buffer;
    while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0)
        XXH3_64bits_update(state.get(), buffer.data(), static_cast<std::size_t>(in.gcount()));
    hash_ = XXH3_64bits_digest(state.get());
    return *this;
}

fingerprint& fingerprint::add_folder(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end()); // the same name on every file system
    for (const auto& file : files) add_file(file);
    return *this;
}

std::string fingerprint::hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
}

} // namespace grader
