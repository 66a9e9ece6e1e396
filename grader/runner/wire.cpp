#include "runner/wire.hpp"

#include <bit>

namespace grader {

void put_bone_pose(fw::byte_writer& out, const bone_pose& p) {
    out.quat_wxyz(p.rotation);
    out.f32(p.scale);
    out.vec3(p.translation);
}

void put_bone_poses(fw::byte_writer& out, const std::vector<bone_pose>& poses) {
    out.u32(static_cast<std::uint32_t>(poses.size()));
    for (const bone_pose& p : poses) put_bone_pose(out, p);
}

void put_text(fw::byte_writer& out, const std::string& text) {
    out.u32(static_cast<std::uint32_t>(text.size()));
    out.bytes(text);
}

void put_vec4(fw::byte_writer& out, const glm::vec4& v) {
    for (int i = 0; i < 4; ++i) out.f32(v[i]);
}

void put_mat4(fw::byte_writer& out, const glm::mat4& m) {
    for (int column = 0; column < 4; ++column) put_vec4(out, m[column]);
}

void wire_reader::need(std::size_t count) const {
    if (bytes_.size() - offset_ < count)
        throw wire_error("message cut short: needs " + std::to_string(count) + " more bytes at byte " +
                         std::to_string(offset_) + " of " + std::to_string(bytes_.size()));
}

std::uint32_t wire_reader::u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes_[offset_ + i])) << (8 * i);
    offset_ += 4;
    return v;
}

float wire_reader::f32() {
    return std::bit_cast<float>(u32());
}

glm::vec3 wire_reader::vec3() {
    const float x = f32(), y = f32(), z = f32();
    return {x, y, z};
}

glm::vec4 wire_reader::vec4() {
    const float x = f32(), y = f32(), z = f32(), w = f32();
    return {x, y, z, w};
}

glm::mat4 wire_reader::mat4() {
    glm::mat4 m;
    for (int column = 0; column < 4; ++column) m[column] = vec4();
    return m;
}

glm::quat wire_reader::quat_wxyz() {
    const float w = f32(), x = f32(), y = f32(), z = f32();
    return glm::quat(w, x, y, z);
}

bone_pose wire_reader::pose() {
    bone_pose p;
    p.rotation = quat_wxyz();
    p.scale = f32();
    p.translation = vec3();
    return p;
}

std::vector<bone_pose> wire_reader::poses(std::uint32_t max_count) {
    const std::uint32_t count = u32();
    if (count > max_count)
        throw wire_error("message has " + std::to_string(count) + " transforms, at most " +
                         std::to_string(max_count) + " expected");
    need(static_cast<std::size_t>(count) * 32);
    std::vector<bone_pose> result(count);
    for (bone_pose& p : result) p = pose();
    return result;
}

std::string wire_reader::text(std::uint32_t max_length) {
    const std::uint32_t length = u32();
    if (length > max_length)
        throw wire_error("text of " + std::to_string(length) + " bytes, at most " +
                         std::to_string(max_length));
    return bytes(length);
}

std::string wire_reader::bytes(std::size_t count) {
    return std::string(view(count));
}

std::string_view wire_reader::view(std::size_t count) {
    need(count);
    const std::string_view result = bytes_.substr(offset_, count);
    offset_ += count;
    return result;
}

void wire_reader::expect_end() const {
    if (!at_end())
        throw wire_error("message has " + std::to_string(bytes_.size() - offset_) + " bytes too many");
}

} // namespace grader
