#pragma once
// Files for tests: a file's whole bytes, and a fresh temporary folder removed at the end of scope.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace test_support {

// Empty when the file cannot be read.
inline std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct temp_folder {
    std::filesystem::path path;
    explicit temp_folder(const std::string& prefix = "skinning-test") {
        std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
        path = mkdtemp(pattern.data());
    }
    temp_folder(const temp_folder&) = delete;
    temp_folder& operator=(const temp_folder&) = delete;
    ~temp_folder() { std::filesystem::remove_all(path); }
};

} // namespace test_support
