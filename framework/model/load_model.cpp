#include "model/load_model.hpp"

#include "model/asset_format.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace fw {
namespace {

// Tolerances of the validation; assets/FORMAT.md documents them.
constexpr float quat_length_tolerance = 1e-3f; // | |q| - 1 | must not exceed this
constexpr float min_normal_length = 1e-6f;     // shorter normals count as zero
constexpr int weight_sum = 255;                // the two u8 weights sum to 255 (1.0) ...
constexpr int weight_sum_tolerance = 1;        // ... give or take one (independent rounding)

std::string num(std::uint64_t v) {
    return std::to_string(v);
}
std::string num(std::int64_t v) {
    return std::to_string(v);
}
std::string num(int v) {
    return std::to_string(v);
}

// Shortest text that reads back as the same float; "nan", "inf", "-inf" for the non-finite.
std::string num(float v) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, v);
    return std::string(text, result.ptr);
}

// "1 byte", "2 bytes"; "1 vertex", "4 vertices" with the plural given.
std::string plural(std::uint64_t n, const char* one, const char* many = nullptr) {
    if (n == 1) return "1 " + std::string(one);
    return num(n) + " " + (many != nullptr ? std::string(many) : std::string(one) + "s");
}

// The whole file as bytes. The size is the file's real size on disk, never a count from inside it.
std::string read_bytes(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code error;
    const auto status = std::filesystem::status(file, error);
    if (!std::filesystem::exists(status)) throw asset_error(name + ": file not found");
    if (!std::filesystem::is_regular_file(status)) throw asset_error(name + ": not a regular file");
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) throw asset_error(name + ": cannot open the file for reading");
    const std::streamoff size = in.tellg();
    if (size < 0) throw asset_error(name + ": cannot read the file");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    in.read(bytes.data(), size);
    if (!in || in.gcount() != size) throw asset_error(name + ": cannot read the file");
    return bytes;
}

// A cursor over a file's bytes (not owned): decodes little-endian fields one by one and knows which
// record it is in, so that every message says the file, the record and the byte offset.
class byte_reader {
  public:
    byte_reader(std::string_view bytes, const std::string& name) : file_(name), bytes_(bytes) {}

    std::uint64_t size() const { return bytes_.size(); }

    // The fields read next belong to record `index` of `kind` ("vertex", "bone", ...).
    void begin(const char* kind, std::uint64_t index) {
        kind_ = kind, index_ = index, record_start_ = offset_;
    }

    std::uint8_t u8() {
        need(1);
        return static_cast<std::uint8_t>(bytes_[offset_++]);
    }
    std::uint32_t u32() {
        need(4);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i)
            v |= std::uint32_t{static_cast<std::uint8_t>(bytes_[offset_ + i])} << (8 * i);
        offset_ += 4;
        return v;
    }
    std::int32_t i32() { return std::bit_cast<std::int32_t>(u32()); }

    // Every float of the format must be finite.
    float f32(const std::string& field) {
        const std::uint64_t at = offset_;
        const float v = std::bit_cast<float>(u32());
        if (!std::isfinite(v))
            fail(field + " (byte " + num(at) + ") is " + num(v) + ", expected a finite number");
        return v;
    }
    glm::vec3 vec3(const std::string& field) {
        const float x = f32(field + ".x");
        const float y = f32(field + ".y");
        const float z = f32(field + ".z");
        return {x, y, z};
    }
    // Stored (w, x, y, z); must be a unit quaternion within quat_length_tolerance.
    glm::quat unit_quat_wxyz(const std::string& field) {
        const float w = f32(field + ".w");
        const float x = f32(field + ".x");
        const float y = f32(field + ".y");
        const float z = f32(field + ".z");
        const glm::quat q(w, x, y, z);
        const float length = glm::length(q);
        if (!(std::abs(length - 1.f) <= quat_length_tolerance))
            fail(field + " (w, x, y, z) = (" + num(w) + ", " + num(x) + ", " + num(y) + ", " + num(z) +
                 ") has length " + num(length) + ", expected 1 within " + num(quat_length_tolerance));
        return q;
    }

    // Checked before anything is allocated: the file must be exactly `expected` bytes, as the
    // `layout` read from its header ("4 vertices and 6 indices") requires.
    void expect_size(std::uint64_t expected, const std::string& layout) const {
        const std::string sizes =
            layout + " need " + plural(expected, "byte") + ", the file has " + num(size());
        if (size() < expected) fail("truncated: " + sizes);
        if (size() > expected) fail(plural(size() - expected, "trailing byte") + ": " + sizes);
    }

    [[noreturn]] void fail(const std::string& what) const { throw asset_error(where() + what); }

  private:
    void need(std::uint64_t n) const {
        if (size() - offset_ < n)
            fail("truncated: needs " + plural(n, "byte") + " at byte " + num(offset_) + ", the file has " +
                 plural(size(), "byte"));
    }
    std::string where() const {
        if (kind_ == nullptr) return file_ + ": ";
        return file_ + ": " + kind_ + " " + num(index_) + " (byte " + num(record_start_) + "): ";
    }

    std::string file_;
    std::string_view bytes_;
    std::uint64_t offset_ = 0;
    const char* kind_ = nullptr; // no record yet: the header
    std::uint64_t index_ = 0;
    std::uint64_t record_start_ = 0;
};

void check_bone_count_argument(int bone_count) {
    if (bone_count < 1 || bone_count > max_bones)
        throw std::invalid_argument("bone_count must be 1.." + num(max_bones) + ", is " + num(bone_count));
}

// --- skeleton ---

void check_skeleton_size(const byte_reader& in, std::uint32_t count) {
    if (count == 0) in.fail("the skeleton has 0 bones, needs at least 1");
    if (count > max_bones)
        in.fail("the skeleton has " + num(std::uint64_t{count}) + " bones, more than max_bones = " +
                num(max_bones) + " (the size of the shader's bone arrays)");
    using namespace asset_format;
    in.expect_size(skeleton_header_size + std::uint64_t{count} * bone_record_size, plural(count, "bone"));
}

// Topological order with a single root: bone 0 has parent -1, every other bone a parent before it.
void check_parent(const byte_reader& in, std::int32_t parent, int index) {
    const std::string p = "parent " + num(std::int64_t{parent});
    if (index == 0) {
        if (parent != -1) in.fail(p + ": bone 0 must be the root, with parent -1");
    } else if (parent == -1) {
        in.fail(p + " makes a second root: only bone 0 may have parent -1");
    } else if (parent < -1) {
        in.fail(p + " is negative: only -1 (the root, bone 0) is allowed");
    } else if (parent >= index) {
        in.fail(p + " is not smaller than the bone's own index " + num(index) +
                " (a parent must come before its children)");
    }
}

bone read_bone(byte_reader& in, int index) {
    bone b;
    b.parent_id = in.i32();
    check_parent(in, b.parent_id, index);
    b.offset = in.vec3("offset");
    b.rotation = in.unit_quat_wxyz("rotation");
    return b;
}

// --- mesh ---

void check_mesh_size(const byte_reader& in, std::uint32_t vertex_count, std::uint32_t index_count) {
    if (vertex_count == 0) in.fail("the mesh has 0 vertices");
    if (index_count == 0) in.fail("the mesh has 0 indices (no triangles)");
    if (index_count % 3 != 0)
        in.fail("index count " + num(std::uint64_t{index_count}) + " is not a multiple of 3 (triangles)");
    using namespace asset_format;
    const std::uint64_t expected = mesh_header_size + std::uint64_t{vertex_count} * vertex_record_size +
                                   std::uint64_t{index_count} * index_size;
    in.expect_size(expected, plural(vertex_count, "vertex", "vertices") + " and " +
                                 plural(index_count, "index", "indices"));
}

void check_normal(const byte_reader& in, const glm::vec3& n) {
    if (!(glm::length(n) >= min_normal_length))
        in.fail("normal (" + num(n.x) + ", " + num(n.y) + ", " + num(n.z) + ") has zero length (below " +
                num(min_normal_length) + ")");
}

void check_bone_ids(const byte_reader& in, const std::array<std::uint8_t, 2>& ids, int bone_count) {
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] >= bone_count)
            in.fail("bone id " + num(int{ids[i]}) + " (bone_id[" + num(std::uint64_t{i}) +
                    "]) is out of range: the skeleton has " + plural(bone_count, "bone"));
}

void check_weights(const byte_reader& in, const std::array<std::uint8_t, 2>& weights) {
    const int sum = weights[0] + weights[1];
    if (std::abs(sum - weight_sum) > weight_sum_tolerance)
        in.fail("bone weights sum to " + num(sum) + " (" + num(int{weights[0]}) + " + " +
                num(int{weights[1]}) + "), expected " + num(weight_sum) + " (" +
                num(weight_sum - weight_sum_tolerance) + ".." + num(weight_sum + weight_sum_tolerance) +
                " tolerated)");
}

vertex read_vertex(byte_reader& in, int bone_count) {
    vertex v;
    v.position = in.vec3("position");
    v.normal = in.vec3("normal");
    check_normal(in, v.normal);
    for (auto& id : v.bone_id) id = in.u8();
    for (auto& weight : v.bone_weight) weight = in.u8();
    check_bone_ids(in, v.bone_id, bone_count);
    check_weights(in, v.bone_weight);
    return v;
}

std::uint32_t read_index(byte_reader& in, std::uint64_t position, std::uint32_t vertex_count) {
    const std::uint32_t index = in.u32();
    if (index >= vertex_count)
        in.fail("vertex index " + num(std::uint64_t{index}) + " (triangle " + num(position / 3) +
                ") is out of range: the mesh has " + plural(vertex_count, "vertex", "vertices"));
    return index;
}

// --- pose ---

void check_pose_size(const byte_reader& in, int bone_count) {
    const std::uint64_t record = asset_format::pose_record_size;
    const std::uint64_t expected = std::uint64_t(bone_count) * record;
    if (in.size() == expected) return;
    const std::string skeleton =
        "the skeleton has " + plural(bone_count, "bone") + " (" + plural(expected, "byte") + ")";
    if (in.size() % record == 0)
        in.fail("the pose has " + plural(in.size() / record, "bone") + " (" + plural(in.size(), "byte") +
                "), but " + skeleton);
    in.fail("the file has " + plural(in.size(), "byte") + ", not a whole number of " + num(record) +
            "-byte bone records; " + skeleton);
}

bone_pose read_bone_pose(byte_reader& in) {
    bone_pose p;
    p.rotation = in.unit_quat_wxyz("rotation");
    p.scale = in.f32("scale");
    if (!(p.scale > 0.f)) in.fail("scale is " + num(p.scale) + ", expected a positive number");
    p.translation = in.vec3("translation");
    return p;
}

} // namespace

std::vector<bone> parse_skeleton(std::string_view bytes, const std::string& name) {
    byte_reader in(bytes, name);
    const std::uint32_t count = in.u32();
    check_skeleton_size(in, count);
    std::vector<bone> bones;
    bones.reserve(count);
    for (int i = 0; i < static_cast<int>(count); ++i) {
        in.begin("bone", static_cast<std::uint64_t>(i));
        bones.push_back(read_bone(in, i));
    }
    return bones;
}

mesh parse_mesh(std::string_view bytes, const std::string& name, int bone_count) {
    check_bone_count_argument(bone_count);
    byte_reader in(bytes, name);
    const std::uint32_t vertex_count = in.u32();
    const std::uint32_t index_count = in.u32();
    check_mesh_size(in, vertex_count, index_count);
    mesh m;
    m.vertices.reserve(vertex_count);
    for (std::uint64_t i = 0; i < vertex_count; ++i) {
        in.begin("vertex", i);
        m.vertices.push_back(read_vertex(in, bone_count));
    }
    m.indices.reserve(index_count);
    for (std::uint64_t i = 0; i < index_count; ++i) {
        in.begin("index", i);
        m.indices.push_back(read_index(in, i, vertex_count));
    }
    return m;
}

pose parse_pose(std::string_view bytes, const std::string& name, int bone_count) {
    check_bone_count_argument(bone_count);
    byte_reader in(bytes, name);
    check_pose_size(in, bone_count);
    pose p;
    p.reserve(static_cast<std::size_t>(bone_count));
    for (int i = 0; i < bone_count; ++i) {
        in.begin("bone", static_cast<std::uint64_t>(i));
        p.push_back(read_bone_pose(in));
    }
    return p;
}

std::vector<bone> load_skeleton(const std::filesystem::path& file) {
    return parse_skeleton(read_bytes(file), file.string());
}

// The bone count is checked before the file is read, so a bad argument is named first.
mesh load_mesh(const std::filesystem::path& file, int bone_count) {
    check_bone_count_argument(bone_count);
    return parse_mesh(read_bytes(file), file.string(), bone_count);
}

pose load_pose(const std::filesystem::path& file, int bone_count) {
    check_bone_count_argument(bone_count);
    return parse_pose(read_bytes(file), file.string(), bone_count);
}

namespace {

// Any entry counts, a dangling link or a folder too: reading it then says what is wrong with it,
// rather than the name silently not counting.
bool entry_exists(const std::filesystem::path& path) {
    std::error_code error;
    return std::filesystem::exists(std::filesystem::symlink_status(path, error));
}

// Our name of a file or the course's 2021 one, whichever is there (ours when neither is, so that
// the message names the file this project writes). Both would leave it to chance which is read.
std::filesystem::path one_of(const std::filesystem::path& folder, const char* ours, const char* course_2021) {
    const bool has_ours = entry_exists(folder / ours);
    const bool has_2021 = entry_exists(folder / course_2021);
    if (has_ours && has_2021)
        throw asset_error(folder.string() + ": both " + ours + " and " + course_2021 +
                          " (the course's 2021 name of the same file) are there; it is ambiguous which "
                          "to read: keep one of them");
    return folder / (has_2021 ? course_2021 : ours);
}

} // namespace

model_files find_model_files(const std::filesystem::path& folder) {
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error))
        throw asset_error(folder.string() + ": model folder not found (or not a folder)");
    model_files files;
    files.skeleton = one_of(folder, asset_format::skeleton_file, asset_format::skeleton_file_2021);
    files.mesh = one_of(folder, asset_format::mesh_file, asset_format::mesh_file_2021);
    for (int i = 0; entry_exists(folder / asset_format::pose_file(i)); ++i)
        files.poses.push_back(folder / asset_format::pose_file(i));
    if (files.poses.empty())
        throw asset_error(folder.string() + ": no poses: " + asset_format::pose_file(0) +
                          " not found (a model needs pose_0.bin, pose_1.bin, ... numbered from 0)");
    return files;
}

model load_model(const std::filesystem::path& folder) {
    const model_files files = find_model_files(folder);
    model m;
    m.bones = load_skeleton(files.skeleton);
    const int bone_count = static_cast<int>(m.bones.size());
    m.skin = load_mesh(files.mesh, bone_count);
    for (const std::filesystem::path& file : files.poses) m.poses.push_back(load_pose(file, bone_count));
    return m;
}

} // namespace fw
