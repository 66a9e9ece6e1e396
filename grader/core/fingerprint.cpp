#include "core/fingerprint.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace grader {

fingerprint& fingerprint::add(const std::string& text) {
    for (unsigned char c : text) hash_ = (hash_ ^ c) * 1099511628211ull;
    // A separator, so that "ab" + "c" differs from "a" + "bc".
    hash_ = (hash_ ^ 0xff) * 1099511628211ull;
    return *this;
}

fingerprint& fingerprint::add_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return add(file.filename().string()).add(bytes.str());
}

std::string fingerprint::hex() const {
    std::ostringstream text;
    text << std::hex << std::setw(16) << std::setfill('0') << hash_;
    return text.str();
}

} // namespace grader
