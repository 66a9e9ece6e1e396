// The model loader: the course's 2021 layout, the round trip through save_model, and one test per
// kind of bad file, each checking that the message names the file and the specific problem.

#include "model/asset_format.hpp"
#include "model/load_model.hpp"
#include "model/save_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// ---------------------------------------------------------------------------------------------
// Bytes written by hand, independently of save_model.

class le_bytes {
  public:
    le_bytes& u8(std::uint8_t v) {
        data.push_back(static_cast<char>(v));
        return *this;
    }
    le_bytes& u32(std::uint32_t v) {
        u8(v & 0xFF), u8((v >> 8) & 0xFF), u8((v >> 16) & 0xFF), u8((v >> 24) & 0xFF);
        return *this;
    }
    le_bytes& i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }
    le_bytes& f32(float v) { return u32(std::bit_cast<std::uint32_t>(v)); }

    std::string data;
};

std::string read_file(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& file, const std::string& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    ASSERT_TRUE(out) << file;
}

// A fresh folder per test, removed afterwards.
class temp_folder {
  public:
    temp_folder() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string name = std::string("skinning_test_loader_") + info->test_suite_name() + "_" +
                                 info->name() + "_" + std::to_string(std::random_device{}());
        path = fs::temp_directory_path() / name;
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~temp_folder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    temp_folder(const temp_folder&) = delete;
    temp_folder& operator=(const temp_folder&) = delete;

    fs::path path;
};

// ---------------------------------------------------------------------------------------------
// The course's layout, written by hand: 3 bones, 4 vertices, 2 triangles, 6 poses.

TEST(Loader, HandWrittenBytesAreLittleEndian) {
    // 1.5f is 0x3FC00000: little-endian bytes 00 00 C0 3F. Checks the test's own writer.
    EXPECT_EQ(le_bytes{}.f32(1.5f).data, std::string("\x00\x00\xC0\x3F", 4));
    EXPECT_EQ(le_bytes{}.i32(-2).data, std::string("\xFE\xFF\xFF\xFF", 4));
    EXPECT_EQ(le_bytes{}.u32(0x01020304).data, std::string("\x04\x03\x02\x01", 4));
}

TEST(Loader, ReadsTheCourseLayoutWrittenByHand) {
    temp_folder dir;

    le_bytes skeleton;
    skeleton.u32(3);
    skeleton.i32(-1).f32(0.f).f32(0.f).f32(1.f).f32(1.f).f32(0.f).f32(0.f).f32(0.f); // w first
    skeleton.i32(0).f32(0.25f).f32(-0.5f).f32(1.5f).f32(0.7f).f32(0.1f).f32(0.5f).f32(-0.5f);
    skeleton.i32(1).f32(-3.f).f32(2.f).f32(0.125f).f32(0.f).f32(0.6f).f32(0.f).f32(0.8f);
    write_file(dir.path / "skeleton.bin", skeleton.data);

    le_bytes mesh;
    mesh.data = std::string("\x04\x00\x00\x00\x06\x00\x00\x00", 8); // 4 vertices, 6 indices
    for (int i = 0; i < 4; ++i) {
        const float f = static_cast<float>(i);
        mesh.f32(f).f32(10.f + f).f32(-f);                                                      // position
        mesh.f32(0.f).f32(i % 2 == 0 ? 1.f : -1.f).f32(0.f);                                    // normal
        mesh.u8(static_cast<std::uint8_t>(i % 3)).u8(2);                                        // bone ids
        mesh.u8(static_cast<std::uint8_t>(255 - 60 * i)).u8(static_cast<std::uint8_t>(60 * i)); // weights
    }
    for (std::uint32_t index : {0u, 1u, 2u, 2u, 3u, 0u}) mesh.u32(index);
    write_file(dir.path / "mesh.bin", mesh.data);

    for (int p = 0; p < 6; ++p) {
        le_bytes pose;
        for (int b = 0; b < 3; ++b) {
            pose.f32(0.8f).f32(0.f).f32(b == 1 ? 0.6f : 0.f).f32(b == 1 ? 0.f : 0.6f); // (w, x, y, z)
            pose.f32(1.f + 0.5f * static_cast<float>(p));                              // scale
            pose.f32(static_cast<float>(p)).f32(static_cast<float>(b)).f32(-1.f);      // translation
        }
        write_file(dir.path / ("pose_" + std::to_string(p) + ".bin"), pose.data);
    }

    const model m = fw::load_model(dir.path);

    ASSERT_EQ(m.bones.size(), 3u);
    EXPECT_EQ(m.bones[0].parent_id, -1);
    EXPECT_EQ(m.bones[1].parent_id, 0);
    EXPECT_EQ(m.bones[2].parent_id, 1);
    EXPECT_EQ(m.bones[0].offset, glm::vec3(0.f, 0.f, 1.f));
    EXPECT_EQ(m.bones[1].offset, glm::vec3(0.25f, -0.5f, 1.5f));
    EXPECT_EQ(m.bones[2].offset, glm::vec3(-3.f, 2.f, 0.125f));
    EXPECT_EQ(m.bones[0].rotation.w, 1.f);
    EXPECT_EQ(m.bones[0].rotation.x, 0.f);
    EXPECT_EQ(m.bones[1].rotation.w, 0.7f);
    EXPECT_EQ(m.bones[1].rotation.x, 0.1f);
    EXPECT_EQ(m.bones[1].rotation.y, 0.5f);
    EXPECT_EQ(m.bones[1].rotation.z, -0.5f);
    EXPECT_EQ(m.bones[2].rotation, glm::quat(0.f, 0.6f, 0.f, 0.8f));

    ASSERT_EQ(m.skin.vertices.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE("vertex " + std::to_string(i));
        const vertex& v = m.skin.vertices[static_cast<std::size_t>(i)];
        const float f = static_cast<float>(i);
        EXPECT_EQ(v.position, glm::vec3(f, 10.f + f, -f));
        EXPECT_EQ(v.normal, glm::vec3(0.f, i % 2 == 0 ? 1.f : -1.f, 0.f));
        EXPECT_EQ(v.bone_id[0], i % 3);
        EXPECT_EQ(v.bone_id[1], 2);
        EXPECT_EQ(v.bone_weight[0], 255 - 60 * i);
        EXPECT_EQ(v.bone_weight[1], 60 * i);
    }
    EXPECT_EQ(m.skin.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 3, 0}));

    ASSERT_EQ(m.poses.size(), 6u);
    for (int p = 0; p < 6; ++p) {
        ASSERT_EQ(m.poses[static_cast<std::size_t>(p)].size(), 3u);
        for (int b = 0; b < 3; ++b) {
            SCOPED_TRACE("pose " + std::to_string(p) + " bone " + std::to_string(b));
            const bone_pose& bp = m.poses[static_cast<std::size_t>(p)][static_cast<std::size_t>(b)];
            EXPECT_EQ(bp.rotation.w, 0.8f);
            EXPECT_EQ(bp.rotation.x, 0.f);
            EXPECT_EQ(bp.rotation.y, b == 1 ? 0.6f : 0.f);
            EXPECT_EQ(bp.rotation.z, b == 1 ? 0.f : 0.6f);
            EXPECT_EQ(bp.scale, 1.f + 0.5f * static_cast<float>(p));
            EXPECT_EQ(bp.translation, glm::vec3(static_cast<float>(p), static_cast<float>(b), -1.f));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// A valid small model, saved with save_model, to corrupt one thing at a time.

constexpr int bone_count = 3;
constexpr int vertex_count = 4;

model small_model(int pose_count = 6) {
    model m;
    m.bones = {
        {-1, {0.f, 0.f, 0.f}, {1.f, 0.f, 0.f, 0.f}},
        {0, {0.f, 0.f, 1.f}, glm::angleAxis(0.5f, glm::normalize(glm::vec3(1.f, 2.f, 3.f)))},
        {1, {0.f, 0.5f, 1.5f}, {0.f, 0.f, 0.f, 1.f}},
    };
    for (int i = 0; i < vertex_count; ++i) {
        const float f = static_cast<float>(i);
        vertex v;
        v.position = {f, -2.f * f, 0.5f + f};
        v.normal = glm::normalize(glm::vec3(1.f, f, 2.f));
        v.bone_id = {static_cast<std::uint8_t>(i % bone_count),
                     static_cast<std::uint8_t>((i + 1) % bone_count)};
        v.bone_weight = {static_cast<std::uint8_t>(200 - 10 * i), static_cast<std::uint8_t>(55 + 10 * i)};
        m.skin.vertices.push_back(v);
    }
    m.skin.indices = {0, 1, 2, 2, 3, 0};
    for (int p = 0; p < pose_count; ++p) {
        pose ps;
        for (int b = 0; b < bone_count; ++b) {
            bone_pose bp;
            bp.rotation = glm::angleAxis(0.1f * static_cast<float>(p + b), glm::vec3(0.f, 0.f, 1.f));
            bp.scale = 1.f + 0.1f * static_cast<float>(p);
            bp.translation = {0.f, static_cast<float>(b), 0.25f * static_cast<float>(p)};
            ps.push_back(bp);
        }
        m.poses.push_back(ps);
    }
    return m;
}

void expect_equal(const model& a, const model& b) {
    ASSERT_EQ(a.bones.size(), b.bones.size());
    for (std::size_t i = 0; i < a.bones.size(); ++i) {
        EXPECT_EQ(a.bones[i].parent_id, b.bones[i].parent_id) << "bone " << i;
        EXPECT_EQ(a.bones[i].offset, b.bones[i].offset) << "bone " << i;
        EXPECT_EQ(a.bones[i].rotation, b.bones[i].rotation) << "bone " << i;
    }
    ASSERT_EQ(a.skin.vertices.size(), b.skin.vertices.size());
    for (std::size_t i = 0; i < a.skin.vertices.size(); ++i) {
        EXPECT_EQ(a.skin.vertices[i].position, b.skin.vertices[i].position) << "vertex " << i;
        EXPECT_EQ(a.skin.vertices[i].normal, b.skin.vertices[i].normal) << "vertex " << i;
        EXPECT_EQ(a.skin.vertices[i].bone_id, b.skin.vertices[i].bone_id) << "vertex " << i;
        EXPECT_EQ(a.skin.vertices[i].bone_weight, b.skin.vertices[i].bone_weight) << "vertex " << i;
    }
    EXPECT_EQ(a.skin.indices, b.skin.indices);
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (std::size_t p = 0; p < a.poses.size(); ++p) {
        ASSERT_EQ(a.poses[p].size(), b.poses[p].size()) << "pose " << p;
        for (std::size_t i = 0; i < a.poses[p].size(); ++i) {
            EXPECT_EQ(a.poses[p][i].rotation, b.poses[p][i].rotation) << "pose " << p << " bone " << i;
            EXPECT_EQ(a.poses[p][i].scale, b.poses[p][i].scale) << "pose " << p << " bone " << i;
            EXPECT_EQ(a.poses[p][i].translation, b.poses[p][i].translation) << "pose " << p << " bone " << i;
        }
    }
}

TEST(Loader, RoundTripThroughSaveModel) {
    temp_folder dir;
    const model original = small_model();
    fw::save_model(dir.path, original);
    expect_equal(fw::load_model(dir.path), original);
}

// --- how many poses, and the file names ---

TEST(Loader, ReadsEveryPoseThereIs) {
    for (const int count : {8, 1}) {
        SCOPED_TRACE(std::to_string(count) + " poses");
        temp_folder dir;
        const model original = small_model(count);
        fw::save_model(dir.path, original);
        const model loaded = fw::load_model(dir.path);
        EXPECT_EQ(loaded.poses.size(), static_cast<std::size_t>(count));
        expect_equal(loaded, original);
        EXPECT_EQ(fw::find_model_files(dir.path).poses.size(), static_cast<std::size_t>(count));
    }
}

// A missing number ends the list: the poses after it are not read (assets/FORMAT.md).
TEST(Loader, AGapInThePoseNumbersEndsThePoses) {
    temp_folder dir;
    const model original = small_model(8);
    fw::save_model(dir.path, original);
    fs::remove(dir.path / "pose_3.bin");
    const model loaded = fw::load_model(dir.path);
    ASSERT_EQ(loaded.poses.size(), 3u);
    EXPECT_EQ(loaded.poses[2][1].translation, original.poses[2][1].translation);
}

TEST(Loader, ReadsTheCourse2021FileNames) {
    temp_folder dir;
    const model original = small_model();
    fw::save_model(dir.path, original);
    fs::rename(dir.path / "mesh.bin", dir.path / "human.bin");
    fs::rename(dir.path / "skeleton.bin", dir.path / "bones.bin");
    expect_equal(fw::load_model(dir.path), original);
    const fw::model_files files = fw::find_model_files(dir.path);
    EXPECT_EQ(files.mesh, dir.path / "human.bin");
    EXPECT_EQ(files.skeleton, dir.path / "bones.bin");

    // One file under each scheme's name is not ambiguous.
    fs::rename(dir.path / "bones.bin", dir.path / "skeleton.bin");
    expect_equal(fw::load_model(dir.path), original);
}

// Byte offsets of the fields in the files of small_model() (assets/FORMAT.md).
std::size_t vertex_at(int i) {
    return 8 + 28 * static_cast<std::size_t>(i);
}
std::size_t index_at(int i) {
    return vertex_at(vertex_count) + 4 * static_cast<std::size_t>(i);
}
std::size_t bone_at(int i) {
    return 4 + 32 * static_cast<std::size_t>(i);
}
std::size_t pose_bone_at(int i) {
    return 32 * static_cast<std::size_t>(i);
}

// Saves small_model() (optionally changed first) and corrupts its files.
class LoaderRejects : public ::testing::Test {
  protected:
    void SetUp() override { fw::save_model(dir.path, small_model()); }

    fs::path file(const std::string& name) const { return dir.path / name; }
    fs::path mesh_file() const { return file(asset_format::mesh_file); }
    fs::path skeleton_file() const { return file(asset_format::skeleton_file); }
    fs::path pose_file(int i) const { return file(asset_format::pose_file(i)); }

    void patch(const fs::path& f, std::size_t offset, const std::string& bytes) {
        std::string data = read_file(f);
        ASSERT_LE(offset + bytes.size(), data.size()) << f;
        data.replace(offset, bytes.size(), bytes);
        write_file(f, data);
    }
    void patch_u8(const fs::path& f, std::size_t offset, std::uint8_t v) {
        patch(f, offset, le_bytes{}.u8(v).data);
    }
    void patch_u32(const fs::path& f, std::size_t offset, std::uint32_t v) {
        patch(f, offset, le_bytes{}.u32(v).data);
    }
    void patch_i32(const fs::path& f, std::size_t offset, std::int32_t v) {
        patch(f, offset, le_bytes{}.i32(v).data);
    }
    void patch_f32(const fs::path& f, std::size_t offset, float v) {
        patch(f, offset, le_bytes{}.f32(v).data);
    }
    void resize(const fs::path& f, std::size_t size) { fs::resize_file(f, size); }
    void append(const fs::path& f, const std::string& bytes) { write_file(f, read_file(f) + bytes); }

    // The message of the asset_error that load_model throws; fails the test if none is thrown.
    std::string load_error() {
        try {
            fw::load_model(dir.path);
        } catch (const fw::asset_error& e) {
            return e.what();
        }
        ADD_FAILURE() << "load_model accepted the corrupted model";
        return {};
    }

    temp_folder dir;
};

TEST_F(LoaderRejects, NothingWhenTheModelIsValid) {
    EXPECT_NO_THROW(fw::load_model(dir.path));
}

// --- missing or unreadable files ---

TEST_F(LoaderRejects, MissingFolder) {
    const fs::path missing = dir.path / "no_such_model";
    try {
        fw::load_model(missing);
        ADD_FAILURE() << "no error";
    } catch (const fw::asset_error& e) {
        EXPECT_THAT(e.what(), HasSubstr(missing.string()));
        EXPECT_THAT(e.what(), HasSubstr("folder not found"));
    }
}

TEST_F(LoaderRejects, MissingSkeletonFile) {
    fs::remove(skeleton_file());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": file not found"));
}

TEST_F(LoaderRejects, MissingMeshFile) {
    fs::remove(mesh_file());
    EXPECT_THAT(load_error(), HasSubstr(mesh_file().string() + ": file not found"));
}

TEST_F(LoaderRejects, NoPoseAtAll) {
    for (int i = 0; i < 6; ++i) fs::remove(pose_file(i));
    EXPECT_EQ(load_error(), dir.path.string() +
                                ": no poses: pose_0.bin not found (a model needs pose_0.bin, pose_1.bin, ... "
                                "numbered from 0)");
}

// pose_1.bin .. pose_5.bin without pose_0.bin are not poses 0 to 4 renumbered: the list starts at 0.
TEST_F(LoaderRejects, PosesThatDoNotStartAtZero) {
    fs::remove(pose_file(0));
    EXPECT_THAT(load_error(), HasSubstr(": no poses: pose_0.bin not found"));
}

TEST_F(LoaderRejects, BothNamesOfTheMesh) {
    fs::copy_file(mesh_file(), file("human.bin"));
    EXPECT_EQ(load_error(), dir.path.string() +
                                ": both mesh.bin and human.bin (the course's 2021 name of the same file) are "
                                "there; it is ambiguous which to read: keep one of them");
}

TEST_F(LoaderRejects, BothNamesOfTheSkeleton) {
    fs::copy_file(skeleton_file(), file("bones.bin"));
    EXPECT_THAT(load_error(), HasSubstr(dir.path.string() + ": both skeleton.bin and bones.bin "));
}

// A bad file under the 2021 name is named by that name.
TEST_F(LoaderRejects, BrokenFileUnderThe2021Name) {
    fs::rename(skeleton_file(), file("bones.bin"));
    resize(file("bones.bin"), 99);
    EXPECT_THAT(load_error(), HasSubstr(file("bones.bin").string() + ": truncated: 3 bones need 100 bytes"));
}

TEST_F(LoaderRejects, UnreadableFile) {
    fs::remove(pose_file(2));
    fs::create_directory(pose_file(2)); // a folder where the file should be
    EXPECT_THAT(load_error(), HasSubstr(pose_file(2).string() + ": not a regular file"));
}

// --- sizes ---

TEST_F(LoaderRejects, TruncatedMeshHeader) {
    resize(mesh_file(), 5);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("truncated: needs 4 bytes at byte 4, the file has 5 bytes"));
}

TEST_F(LoaderRejects, TruncatedMesh) {
    resize(mesh_file(), index_at(6) - 1);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("truncated: 4 vertices and 6 indices need 144 bytes, the file has 143"));
}

TEST_F(LoaderRejects, TrailingByteInMesh) {
    append(mesh_file(), std::string(1, '\0'));
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message,
                HasSubstr("1 trailing byte: 4 vertices and 6 indices need 144 bytes, the file has 145"));
}

TEST_F(LoaderRejects, TrailingByteInSkeleton) {
    append(skeleton_file(), std::string(1, '\0'));
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string()));
    EXPECT_THAT(message, HasSubstr("1 trailing byte: 3 bones need 100 bytes, the file has 101"));
}

TEST_F(LoaderRejects, EmptySkeletonFile) {
    resize(skeleton_file(), 0);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string()));
    EXPECT_THAT(message, HasSubstr("truncated: needs 4 bytes at byte 0, the file has 0 bytes"));
}

// A hostile count must be refused from the file size, before anything is allocated (under ASan an
// allocation of 0xFFFFFFFF vertices would abort the test; without it, bad_alloc would escape).
TEST_F(LoaderRejects, HugeVertexCount) {
    patch_u32(mesh_file(), 0, 0xFFFFFFFFu);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("truncated: 4294967295 vertices and 6 indices need 120259084292 bytes"));
}

TEST_F(LoaderRejects, HugeIndexCount) {
    patch_u32(mesh_file(), 4, 0xFFFFFFFFu); // a multiple of 3
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("truncated: 4 vertices and 4294967295 indices need"));
}

TEST_F(LoaderRejects, HugeBoneCount) {
    patch_u32(skeleton_file(), 0, 0xFFFFFFFFu);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string()));
    EXPECT_THAT(message, HasSubstr("the skeleton has 4294967295 bones, more than max_bones = 64"));
}

TEST_F(LoaderRejects, MoreThan64Bones) {
    model m = small_model();
    m.bones.resize(65, bone{0, glm::vec3(0.f), glm::quat(1.f, 0.f, 0.f, 0.f)});
    for (pose& p : m.poses) p.resize(65);
    fw::save_model(dir.path, m);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string()));
    EXPECT_THAT(message, HasSubstr("the skeleton has 65 bones, more than max_bones = 64"));
}

TEST_F(LoaderRejects, Exactly64BonesAreAccepted) {
    model m = small_model();
    m.bones.resize(64, bone{0, glm::vec3(0.f), glm::quat(1.f, 0.f, 0.f, 0.f)});
    for (pose& p : m.poses) p.resize(64);
    fw::save_model(dir.path, m);
    EXPECT_EQ(fw::load_model(dir.path).bones.size(), 64u);
}

TEST_F(LoaderRejects, ZeroBones) {
    write_file(skeleton_file(), le_bytes{}.u32(0).data);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string()));
    EXPECT_THAT(message, HasSubstr("the skeleton has 0 bones"));
}

TEST_F(LoaderRejects, ZeroVertices) {
    write_file(mesh_file(), le_bytes{}.u32(0).u32(0).data);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("the mesh has 0 vertices"));
}

TEST_F(LoaderRejects, ZeroIndices) {
    patch_u32(mesh_file(), 4, 0);
    resize(mesh_file(), index_at(0));
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("the mesh has 0 indices"));
}

TEST_F(LoaderRejects, IndexCountNotAMultipleOf3) {
    patch_u32(mesh_file(), 4, 5);
    resize(mesh_file(), index_at(5));
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string()));
    EXPECT_THAT(message, HasSubstr("index count 5 is not a multiple of 3"));
}

TEST_F(LoaderRejects, PoseFileWithTooFewBones) {
    resize(pose_file(3), pose_bone_at(2)); // 2 bone records, the skeleton has 3
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(3).string()));
    EXPECT_THAT(message,
                HasSubstr("the pose has 2 bones (64 bytes), but the skeleton has 3 bones (96 bytes)"));
}

TEST_F(LoaderRejects, PoseFileWithTooManyBones) {
    append(pose_file(0), read_file(pose_file(0)).substr(0, 32));
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(0).string()));
    EXPECT_THAT(message,
                HasSubstr("the pose has 4 bones (128 bytes), but the skeleton has 3 bones (96 bytes)"));
}

TEST_F(LoaderRejects, PoseFileNotAWholeNumberOfRecords) {
    resize(pose_file(1), 95);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(1).string()));
    EXPECT_THAT(message, HasSubstr("the file has 95 bytes, not a whole number of 32-byte bone records; "
                                   "the skeleton has 3 bones (96 bytes)"));
}

// --- the skeleton's hierarchy ---

TEST_F(LoaderRejects, ParentNotSmallerThanOwnIndex) {
    patch_i32(skeleton_file(), bone_at(1), 1);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 1 (byte 36): "));
    EXPECT_THAT(message, HasSubstr("parent 1 is not smaller than the bone's own index 1"));
}

TEST_F(LoaderRejects, ParentAfterTheBone) {
    patch_i32(skeleton_file(), bone_at(1), 2);
    EXPECT_THAT(load_error(),
                HasSubstr("bone 1 (byte 36): parent 2 is not smaller than the bone's own index 1"));
}

TEST_F(LoaderRejects, ParentBelowMinusOne) {
    patch_i32(skeleton_file(), bone_at(2), -2);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 2 (byte 68): "));
    EXPECT_THAT(message, HasSubstr("parent -2 is negative"));
}

TEST_F(LoaderRejects, RootThatIsNotBone0) {
    patch_i32(skeleton_file(), bone_at(0), 0);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 0 (byte 4): "));
    EXPECT_THAT(message, HasSubstr("parent 0: bone 0 must be the root, with parent -1"));
}

TEST_F(LoaderRejects, SecondRoot) {
    patch_i32(skeleton_file(), bone_at(2), -1);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 2 (byte 68): "));
    EXPECT_THAT(message, HasSubstr("makes a second root"));
}

// --- vertices and indices ---

TEST_F(LoaderRejects, BoneIdOutOfRange) {
    patch_u8(mesh_file(), vertex_at(2) + 25, 3); // bone_id[1] of vertex 2; the skeleton has 3 bones
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": vertex 2 (byte 64): "));
    EXPECT_THAT(message, HasSubstr("bone id 3 (bone_id[1]) is out of range: the skeleton has 3 bones"));
}

TEST_F(LoaderRejects, WeightsNotNormalised) {
    patch_u8(mesh_file(), vertex_at(1) + 26, 200);
    patch_u8(mesh_file(), vertex_at(1) + 27, 0);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": vertex 1 (byte 36): "));
    EXPECT_THAT(message, HasSubstr("bone weights sum to 200 (200 + 0), expected 255"));
}

TEST_F(LoaderRejects, WeightsOverflowing) {
    patch_u8(mesh_file(), vertex_at(3) + 26, 255);
    patch_u8(mesh_file(), vertex_at(3) + 27, 255);
    EXPECT_THAT(load_error(),
                HasSubstr("vertex 3 (byte 92): bone weights sum to 510 (255 + 255), expected 255"));
}

TEST_F(LoaderRejects, WeightSumsWithinOneOf255AreAccepted) {
    patch_u8(mesh_file(), vertex_at(0) + 26, 254), patch_u8(mesh_file(), vertex_at(0) + 27, 0);
    patch_u8(mesh_file(), vertex_at(1) + 26, 128), patch_u8(mesh_file(), vertex_at(1) + 27, 128);
    EXPECT_NO_THROW(fw::load_model(dir.path));
    patch_u8(mesh_file(), vertex_at(1) + 27, 125); // 253
    EXPECT_THAT(load_error(), HasSubstr("vertex 1 (byte 36): bone weights sum to 253 (128 + 125)"));
}

TEST_F(LoaderRejects, IndexOutOfRange) {
    patch_u32(mesh_file(), index_at(4), 4); // the mesh has 4 vertices: 0..3
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": index 4 (byte 136): "));
    EXPECT_THAT(message, HasSubstr("vertex index 4 (triangle 1) is out of range: the mesh has 4 vertices"));
}

TEST_F(LoaderRejects, NaNPosition) {
    patch_f32(mesh_file(), vertex_at(3) + 4, std::numeric_limits<float>::quiet_NaN());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": vertex 3 (byte 92): "));
    EXPECT_THAT(message, HasSubstr("position.y (byte 96) is nan, expected a finite number"));
}

TEST_F(LoaderRejects, InfiniteNormal) {
    patch_f32(mesh_file(), vertex_at(0) + 20, -std::numeric_limits<float>::infinity());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": vertex 0 (byte 8): "));
    EXPECT_THAT(message, HasSubstr("normal.z (byte 28) is -inf, expected a finite number"));
}

TEST_F(LoaderRejects, ZeroLengthNormal) {
    patch(mesh_file(), vertex_at(2) + 12, le_bytes{}.f32(0.f).f32(0.f).f32(0.f).data);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(mesh_file().string() + ": vertex 2 (byte 64): "));
    EXPECT_THAT(message, HasSubstr("normal (0, 0, 0) has zero length"));
}

// --- floats of the skeleton and the poses ---

TEST_F(LoaderRejects, NaNBoneOffset) {
    patch_f32(skeleton_file(), bone_at(1) + 4, std::numeric_limits<float>::quiet_NaN());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 1 (byte 36): "));
    EXPECT_THAT(message, HasSubstr("offset.x (byte 40) is nan"));
}

TEST_F(LoaderRejects, BoneRotationFarFromUnit) {
    patch(skeleton_file(), bone_at(2) + 16, le_bytes{}.f32(0.f).f32(0.f).f32(0.f).f32(0.f).data);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(skeleton_file().string() + ": bone 2 (byte 68): "));
    EXPECT_THAT(message,
                HasSubstr("rotation (w, x, y, z) = (0, 0, 0, 0) has length 0, expected 1 within 0.001"));
}

TEST_F(LoaderRejects, InfInPose) {
    patch_f32(pose_file(4), pose_bone_at(1) + 24, std::numeric_limits<float>::infinity());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(4).string() + ": bone 1 (byte 32): "));
    EXPECT_THAT(message, HasSubstr("translation.y (byte 56) is inf, expected a finite number"));
}

TEST_F(LoaderRejects, PoseQuaternionFarFromUnit) {
    patch(pose_file(2), pose_bone_at(0), le_bytes{}.f32(2.f).f32(0.f).f32(0.f).f32(0.f).data);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(2).string() + ": bone 0 (byte 0): "));
    EXPECT_THAT(message,
                HasSubstr("rotation (w, x, y, z) = (2, 0, 0, 0) has length 2, expected 1 within 0.001"));
}

TEST_F(LoaderRejects, QuaternionTolerance) {
    patch(pose_file(2), pose_bone_at(0), le_bytes{}.f32(1.0009f).f32(0.f).f32(0.f).f32(0.f).data);
    EXPECT_NO_THROW(fw::load_model(dir.path));
    patch(pose_file(2), pose_bone_at(0), le_bytes{}.f32(0.f).f32(0.f).f32(0.9989f).f32(0.f).data);
    EXPECT_THAT(load_error(), HasSubstr("rotation (w, x, y, z) = (0, 0, 0.9989, 0) has length 0.99"));
}

TEST_F(LoaderRejects, NaNQuaternionComponent) {
    patch_f32(pose_file(0), pose_bone_at(2) + 8, std::numeric_limits<float>::quiet_NaN());
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(0).string() + ": bone 2 (byte 64): "));
    EXPECT_THAT(message, HasSubstr("rotation.y (byte 72) is nan"));
}

TEST_F(LoaderRejects, ZeroScale) {
    patch_f32(pose_file(5), pose_bone_at(2) + 16, 0.f);
    const std::string message = load_error();
    EXPECT_THAT(message, HasSubstr(pose_file(5).string() + ": bone 2 (byte 64): "));
    EXPECT_THAT(message, HasSubstr("scale is 0, expected a positive number"));
}

TEST_F(LoaderRejects, NegativeScale) {
    patch_f32(pose_file(5), pose_bone_at(1) + 16, -1.f);
    EXPECT_THAT(load_error(), HasSubstr("bone 1 (byte 32): scale is -1, expected a positive number"));
}

TEST_F(LoaderRejects, InfiniteScale) {
    patch_f32(pose_file(5), pose_bone_at(1) + 16, std::numeric_limits<float>::infinity());
    EXPECT_THAT(load_error(),
                HasSubstr("bone 1 (byte 32): scale (byte 48) is inf, expected a finite number"));
}

// --- the single-file functions ---

TEST(Loader, SingleFileFunctionsCheckTheirBoneCountArgument) {
    temp_folder dir;
    fw::save_model(dir.path, small_model());
    EXPECT_EQ(fw::load_mesh(dir.path / "mesh.bin", 3).vertices.size(), 4u);
    EXPECT_EQ(fw::load_pose(dir.path / "pose_0.bin", 3).size(), 3u);
    EXPECT_THROW(fw::load_mesh(dir.path / "mesh.bin", 0), std::invalid_argument);
    EXPECT_THROW(fw::load_pose(dir.path / "pose_0.bin", 65), std::invalid_argument);
    try {
        fw::load_mesh(dir.path / "mesh.bin", 2); // vertex 1 uses bone 2
        ADD_FAILURE() << "no error";
    } catch (const fw::asset_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("vertex 1 (byte 36): bone id 2 (bone_id[1]) is out of range: "
                                        "the skeleton has 2 bones"));
    }
}

// The in-memory functions read the same bytes as the files and name the file by the name given.
TEST(Loader, InMemoryFunctionsMatchTheFileFunctions) {
    temp_folder dir;
    const model original = small_model();
    fw::save_model(dir.path, original);
    model m;
    m.bones = fw::parse_skeleton(read_file(dir.path / "skeleton.bin"), "skeleton.bin");
    m.skin = fw::parse_mesh(read_file(dir.path / "mesh.bin"), "mesh.bin", bone_count);
    for (std::size_t i = 0; i < original.poses.size(); ++i)
        m.poses.push_back(fw::parse_pose(read_file(dir.path / asset_format::pose_file(static_cast<int>(i))),
                                         "pose", bone_count));
    expect_equal(m, original);

    EXPECT_THROW(fw::parse_mesh(read_file(dir.path / "mesh.bin"), "mesh.bin", 0), std::invalid_argument);
    EXPECT_THROW(fw::parse_pose("", "pose", 65), std::invalid_argument);
    try {
        fw::parse_skeleton(read_file(dir.path / "skeleton.bin").substr(0, 99), "in memory");
        ADD_FAILURE() << "no error";
    } catch (const fw::asset_error& e) {
        EXPECT_STREQ(e.what(), "in memory: truncated: 3 bones need 100 bytes, the file has 99");
    }
}

// ---------------------------------------------------------------------------------------------
// The committed assets (generated by tools/make_human). Fails until assets/human/ exists.

TEST(Loader, LoadsCommittedAssets) {
    const model m = fw::load_model(SKINNING_SOURCE_DIR "/assets/human");
    EXPECT_EQ(m.poses.size(), 6u);
    EXPECT_GE(m.bones.size(), 1u);
    EXPECT_LE(m.bones.size(), static_cast<std::size_t>(max_bones));
    EXPECT_GT(m.skin.vertices.size(), 0u);
    EXPECT_GT(m.skin.indices.size(), 0u);
    for (const pose& p : m.poses) EXPECT_EQ(p.size(), m.bones.size());
}

} // namespace
