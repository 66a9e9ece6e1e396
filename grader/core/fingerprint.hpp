#pragma once
// A stable 64-bit fingerprint (FNV-1a) of texts and files, to name cache entries: the same inputs
// give the same name on every run and machine.

#include <cstdint>
#include <filesystem>
#include <string>

namespace grader {

class fingerprint {
  public:
    fingerprint& add(const std::string& text);
    fingerprint& add_file(const std::filesystem::path& file); // its bytes; a missing file adds its name only
    std::string hex() const;

  private:
    std::uint64_t hash_ = 1469598103934665603ull;
};

} // namespace grader
