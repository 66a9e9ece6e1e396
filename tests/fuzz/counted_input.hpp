#pragma once
// The input of the targets whose loader takes the skeleton's bone count (fuzz_mesh, fuzz_pose):
// byte 0 is the count (modulo 66, so 0 and 65 are out of range), the rest the file.

#include "fuzz_check.hpp"
#include "model/load_model.hpp"

#include <optional>
#include <stdexcept>

namespace fuzz {

// Calls parse(file, name, bone_count). A bad count must be refused with std::invalid_argument, and
// only a bad one; a bad file with an fw::asset_error naming the file. Returns what loaded, or
// nothing after such a refusal; `bone_count` is the count the input chose.
template <class Parse>
auto parse_counted(const std::uint8_t* data, std::size_t size, const std::string& name, Parse parse,
                   int& bone_count) -> std::optional<decltype(parse(std::string_view(), name, 0))> {
    if (size == 0) return std::nullopt;
    bone_count = data[0] % 66;
    const bool valid = bone_count >= 1 && bone_count <= max_bones;
    try {
        auto loaded = parse(bytes(data + 1, size - 1), name, bone_count);
        FUZZ_CHECK(valid);
        return loaded;
    } catch (const std::invalid_argument&) {
        FUZZ_CHECK(!valid);
    } catch (const fw::asset_error& e) {
        FUZZ_CHECK(valid);
        FUZZ_CHECK(names_file(e.what(), name));
    }
    return std::nullopt;
}

} // namespace fuzz
