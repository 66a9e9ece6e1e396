#pragma once
// The bytes the grader and its child processes exchange: requests (what to compute) and replies
// (what the student's code computed). Little-endian, length-checked; a reply that is cut short or
// too long is an error of the child, never something to guess at.

#include "math/bone_pose.hpp"
#include "model/byte_writer.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

struct wire_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void put_bone_pose(fw::byte_writer& out, const bone_pose& p);
void put_bone_poses(fw::byte_writer& out, const std::vector<bone_pose>& poses); // count, then each
void put_text(fw::byte_writer& out, const std::string& text);                   // length, then bytes
void put_vec4(fw::byte_writer& out, const glm::vec4& v);
void put_mat4(fw::byte_writer& out, const glm::mat4& m); // column by column, as OpenGL takes it

class wire_reader {
  public:
    explicit wire_reader(std::string_view bytes) : bytes_(bytes) {}

    std::uint32_t u32();
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    float f32();
    glm::vec3 vec3();
    glm::vec4 vec4();
    glm::mat4 mat4();
    glm::quat quat_wxyz();
    bone_pose pose();
    // A count, then that many transforms; the count may not exceed `max_count`.
    std::vector<bone_pose> poses(std::uint32_t max_count);
    std::string text(std::uint32_t max_length);
    std::string bytes(std::size_t count);
    std::string_view view(std::size_t count); // the same without a copy: valid while the bytes are

    bool at_end() const { return offset_ == bytes_.size(); }
    void expect_end() const; // throws when bytes are left over

  private:
    void need(std::size_t count) const;
    std::string_view bytes_;
    std::size_t offset_ = 0;
};

} // namespace grader
