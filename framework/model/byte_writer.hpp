#pragma once
// Little-endian bytes, whatever the host: the asset files and the grader's messages between
// processes are written through this, and must be the same on every machine.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <bit>
#include <cstdint>
#include <string>

namespace fw {

class byte_writer {
public:
    void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void vec3(const glm::vec3& v) { f32(v.x), f32(v.y), f32(v.z); }
    void quat_wxyz(const glm::quat& q) { f32(q.w), f32(q.x), f32(q.y), f32(q.z); }
    void bytes(const std::string& b) { bytes_ += b; }

    const std::string& data() const { return bytes_; }

private:
    std::string bytes_;
};

} // namespace fw
