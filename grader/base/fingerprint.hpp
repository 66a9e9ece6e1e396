#pragma once
// A stable 64-bit fingerprint (XXH3, chained piece by piece) of texts and files, to name cache
// entries: the same inputs give the same name on every run and machine. XXH3 because the grader
// fingerprints the runner (megabytes) on every run, and a byte-at-a-time hash cost 0.1 s there.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace grader {

class fingerprint {
  public:
    fingerprint& add(std::string_view text);
    fingerprint& add_file(const std::filesystem::path& file);  // its bytes; a missing file adds its name only
    fingerprint& add_folder(const std::filesystem::path& dir); // its files, by name, in name order
    std::string hex() const;

  private:
    std::uint64_t hash_ = 1469598103934665603ull;
};

} // namespace grader
