// assets/human and assets/short_human: the committed files are exactly what tools/make_human
// generates, and they have what the assignment's stages need (a closed, outward-wound skin; sorted bones;
// two weights summing to 255; looping poses with scale, a large turn and a quaternion sign flip; joints
// that stay attached). Every test runs on both models; what differs between them is in model_case.

#include "make_human.hpp"

#include "body_sdf.hpp"
#include "skeleton.hpp"
#include "support/files.hpp"

#include "math/bone_pose.hpp"
#include "model/asset_format.hpp"
#include "model/load_model.hpp"
#include "model/save_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

// What one committed model is and what is expected of it.
struct model_case {
    std::string name;   // the folder under assets/, and the test's name
    std::string option; // make_human's option that writes it
    human::body_plan plan;
    int bones, poses;
    std::size_t min_vertices, max_vertices;
    float height, span; // fingertip to fingertip
    float head_from;    // the height from which on only the head is
    double min_volume, max_volume;
    bool breadth_first; // the bones' numbering (else depth first, as built)
};

std::ostream& operator<<(std::ostream& out, const model_case& c) {
    return out << c.name;
}

// A person of about 65 kg is 0.065 cubic metres; the short one is smaller.
const std::vector<model_case> cases{
    {"human", "", human::standard_plan(), 51, 6, 10000, 30000, 1.76f, 1.6f, 1.55f, 0.04, 0.09, false},
    {"short_human", "--variant ", human::short_plan(), 55, 8, 3000, 12000, 1.48f, 1.35f, 1.28f, 0.035, 0.08,
     true},
};

fs::path folder_of(const model_case& c) {
    return fs::path(SKINNING_SOURCE_DIR) / "assets" / c.name;
}

// Loaded once per model for all the tests.
const model& assets_of(const model_case& c) {
    static std::map<std::string, model> loaded;
    auto found = loaded.find(c.name);
    if (found == loaded.end()) found = loaded.emplace(c.name, fw::load_model(folder_of(c))).first;
    return found->second;
}

class Assets : public testing::TestWithParam<model_case> {
  protected:
    const model_case& expected() const { return GetParam(); }
    const model& assets() const { return assets_of(GetParam()); }
};

// Global transforms as the slides compute them: root copied, every other bone parent * local.
std::vector<bone_pose> global_transforms(const model& m, const pose& p) {
    std::vector<bone_pose> g(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        g[i] = m.bones[i].parent_id < 0 ? p[i] : g[static_cast<std::size_t>(m.bones[i].parent_id)] * p[i];
    return g;
}

float dot(const glm::quat& a, const glm::quat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// The angle of the rotation taking a to b, in degrees, whatever the signs of the stored quaternions.
double rotation_angle_degrees(const glm::quat& a, const glm::quat& b) {
    const double d = std::min(1.0, std::abs(static_cast<double>(dot(a, b))));
    return 2.0 * std::acos(d) * 180.0 / 3.14159265358979323846;
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

int next_pose(const model& m, int i) {
    return (i + 1) % static_cast<int>(m.poses.size());
}

TEST_P(Assets, GeneratorReproducesTheCommittedFilesByteForByte) {
    const test_support::temp_folder folder("test_human_assets");
    fw::save_model(folder.path, make_human(expected().plan));
    const std::string rerun = "rerun make_human " + expected().option + "assets/" + expected().name;
    const fw::model_files written = fw::find_model_files(folder.path);
    EXPECT_EQ(static_cast<std::size_t>(expected().poses), written.poses.size());
    std::vector<fs::path> files{written.mesh, written.skeleton};
    files.insert(files.end(), written.poses.begin(), written.poses.end());
    for (const fs::path& file : files) {
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        const std::string generated = test_support::read_file(file);
        const std::string stored = test_support::read_file(folder_of(expected()) / name);
        ASSERT_FALSE(generated.empty()) << "the generator wrote no " << name;
        ASSERT_FALSE(stored.empty()) << (folder_of(expected()) / name).string()
                                     << " is missing or empty: " << rerun;
        const auto mismatch = std::mismatch(generated.begin(), generated.end(), stored.begin(), stored.end());
        if (mismatch.first != generated.end() || mismatch.second != stored.end()) {
            ADD_FAILURE() << name << " differs from the committed file at byte "
                          << (mismatch.first - generated.begin()) << " (generated " << generated.size()
                          << " bytes, committed " << stored.size() << " bytes): " << rerun;
        }
    }
    std::size_t in_folder = 0, committed = 0;
    for (const auto& entry : fs::directory_iterator(folder.path)) in_folder += entry.is_regular_file();
    for (const auto& entry : fs::directory_iterator(folder_of(expected())))
        committed += entry.is_regular_file();
    EXPECT_EQ(files.size(), in_folder) << "the generator writes exactly the asset files";
    EXPECT_EQ(files.size(), committed) << "the committed folder holds exactly the generated files";
}

// The generator skips a limb's shapes where a bound shows they cannot change the field; the bound must
// hold wherever the surface is, or a hand or foot could lose a piece without any other test noticing.
// On assets/human only: every plan's body is built at the standard proportions from the same limbs
// (the short human is stretched afterwards), and there the surface is where the field is zero.
TEST(HumanAssets, GeneratorCullingNeverChangesTheBodyField) {
    const human::skeleton_layout skeleton = human::build_skeleton();
    const human::body_sdf body(skeleton);
    std::size_t changed = 0;
    for (const vertex& v : assets_of(cases[0]).skin.vertices)
        for (const float offset : {-0.01f, 0.0f, 0.01f, 0.04f}) {
            const glm::dvec3 p(v.position + offset * v.normal);
            changed += body.distance(p) != body.distance_without_culling(p);
        }
    EXPECT_EQ(0u, changed);
}

TEST_P(Assets, MeshHasABudgetSizedIndexedTriangleList) {
    const mesh& skin = assets().skin;
    EXPECT_GE(skin.vertices.size(), expected().min_vertices);
    EXPECT_LE(skin.vertices.size(), expected().max_vertices);
    ASSERT_EQ(0u, skin.indices.size() % 3);
    ASSERT_GT(skin.indices.size(), 0u);
    for (std::size_t t = 0; t < skin.indices.size(); t += 3) {
        const std::uint32_t a = skin.indices[t], b = skin.indices[t + 1], c = skin.indices[t + 2];
        ASSERT_LT(std::max({a, b, c}), skin.vertices.size()) << "triangle " << t / 3;
        ASSERT_TRUE(a != b && b != c && a != c) << "triangle " << t / 3 << " repeats a vertex";
    }
}

TEST_P(Assets, MeshIsClosedAndWoundCounterClockwiseFromOutside) {
    const mesh& skin = assets().skin;
    // Closed and consistently wound: every directed edge occurs once, and so does its reverse.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::size_t t = 0; t < skin.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++edges[{skin.indices[t + k], skin.indices[t + (k + 1) % 3]}];
    std::size_t unmatched = 0;
    for (const auto& [edge, count] : edges) {
        const auto reverse = edges.find({edge.second, edge.first});
        if (count != 1 || reverse == edges.end() || reverse->second != 1) ++unmatched;
    }
    EXPECT_EQ(0u, unmatched) << "edges not shared by exactly two oppositely wound triangles";

    // Outward: positive enclosed volume, and the faces agree with the vertex normals. A crease where
    // fingers meet may tilt a stray face; a flipped winding would disagree everywhere.
    double volume = 0.0;
    std::size_t disagreeing = 0;
    for (std::size_t t = 0; t < skin.indices.size(); t += 3) {
        const vertex& a = skin.vertices[skin.indices[t]];
        const vertex& b = skin.vertices[skin.indices[t + 1]];
        const vertex& c = skin.vertices[skin.indices[t + 2]];
        const glm::dvec3 pa(a.position), pb(b.position), pc(c.position);
        const glm::dvec3 face = glm::cross(pb - pa, pc - pa);
        volume += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
        if (glm::dot(face, glm::dvec3(a.normal + b.normal + c.normal)) <= 0.0) ++disagreeing;
    }
    EXPECT_GT(volume, expected().min_volume);
    EXPECT_LT(volume, expected().max_volume);
    EXPECT_LE(disagreeing, skin.indices.size() / 3 / 1000)
        << "faces whose winding disagrees with the normals";
}

TEST_P(Assets, VerticesHaveFinitePositionsAndUnitNormals) {
    for (const vertex& v : assets().skin.vertices) {
        ASSERT_TRUE(finite(v.position) && finite(v.normal));
        ASSERT_NEAR(1.0f, glm::length(v.normal), 1e-5f);
    }
}

TEST_P(Assets, StandsOnTheFloorFacingMinusYWithArmsOut) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    float head_front = 0.f, head_back = 0.f;
    for (const vertex& v : assets().skin.vertices) {
        lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
        if (v.position.z > expected().head_from)
            head_front = std::min(head_front, v.position.y), head_back = std::max(head_back, v.position.y);
    }
    EXPECT_NEAR(0.0f, lo.z, 0.005f) << "feet on z = 0";
    EXPECT_NEAR(expected().height, hi.z, 0.03f) << "height";
    EXPECT_NEAR(expected().span, hi.x - lo.x, 0.1f) << "fingertip to fingertip";
    EXPECT_NEAR(-lo.x, hi.x, 0.01f) << "symmetric in x";
    EXPECT_GT(-head_front, head_back) << "the nose and face stick out towards -Y";
}

TEST_P(Assets, SkeletonIsSmallAndTopologicallySorted) {
    const std::vector<bone>& bones = assets().bones;
    EXPECT_EQ(static_cast<std::size_t>(expected().bones), bones.size());
    ASSERT_GE(bones.size(), 1u);
    ASSERT_LE(bones.size(), static_cast<std::size_t>(max_bones));
    EXPECT_EQ(-1, bones[0].parent_id);
    for (std::size_t i = 1; i < bones.size(); ++i) {
        EXPECT_GE(bones[i].parent_id, 0) << "bone " << i << ": only bone 0 is a root";
        EXPECT_LT(bones[i].parent_id, static_cast<int>(i)) << "bone " << i << ": parent after child";
        EXPECT_TRUE(finite(bones[i].offset));
        EXPECT_NEAR(1.0f, glm::length(bones[i].rotation), 1e-6f);
    }
}

// The two models number their bones in two different valid orders, so that code relying on the first
// model's order (a parent just before its child, say) shows on the second.
TEST_P(Assets, BonesAreNumberedInTheModelsOwnOrder) {
    const std::vector<bone>& bones = assets().bones;
    std::vector<int> depth(bones.size(), 0);
    std::size_t after_parent = 0;
    for (std::size_t i = 1; i < bones.size(); ++i) {
        depth[i] = depth[static_cast<std::size_t>(bones[i].parent_id)] + 1;
        after_parent += bones[i].parent_id == static_cast<int>(i) - 1;
    }
    for (std::size_t i = 1; i < bones.size(); ++i) {
        if (expected().breadth_first) {
            EXPECT_GE(depth[i], depth[i - 1]) << "bone " << i << " is less deep than the bone before it";
        } else {
            // Depth first: a bone's parent is the bone before it or one of that bone's ancestors.
            int ancestor = static_cast<int>(i) - 1;
            while (ancestor >= 0 && ancestor != bones[i].parent_id)
                ancestor = bones[static_cast<std::size_t>(ancestor)].parent_id;
            EXPECT_EQ(bones[i].parent_id, ancestor)
                << "bone " << i << " does not continue a depth-first walk";
        }
    }
    if (expected().breadth_first)
        EXPECT_LT(after_parent, bones.size() / 4) << "most bones should not come right after their parent";
    else
        EXPECT_GT(after_parent, bones.size() / 2) << "a limb's bones should follow one another";
}

TEST_P(Assets, EveryVertexHasTwoNearbyRelatedBonesWeighingExactly255) {
    const model& m = assets();
    const int bone_count = static_cast<int>(m.bones.size());
    auto joint = [&](int b) { return m.bones[static_cast<std::size_t>(b)].offset; };
    // A bone's segments run from its joint to its children's joints; a leaf bone is just its joint.
    auto distance_to_bone = [&](int b, const glm::vec3& p) {
        float best = glm::length(p - joint(b));
        for (int c = 0; c < bone_count; ++c) {
            if (m.bones[static_cast<std::size_t>(c)].parent_id != b) continue;
            const glm::vec3 seg = joint(c) - joint(b);
            const float t = std::clamp(glm::dot(p - joint(b), seg) / glm::dot(seg, seg), 0.f, 1.f);
            best = std::min(best, glm::length(p - (joint(b) + t * seg)));
        }
        return best;
    };
    auto related = [&](int a, int b) {
        return a == b || m.bones[static_cast<std::size_t>(a)].parent_id == b ||
               m.bones[static_cast<std::size_t>(b)].parent_id == a;
    };
    // Bones of the midline (pelvis, spine, neck, head) have their joints on x = 0; the others belong to
    // the side their joint is on (the model is symmetric in x).
    auto side = [&](int b) { return std::abs(joint(b).x) < 0.01f ? 0 : (joint(b).x > 0.f ? 1 : -1); };
    for (std::size_t i = 0; i < m.skin.vertices.size(); ++i) {
        const vertex& v = m.skin.vertices[i];
        ASSERT_EQ(255, v.bone_weight[0] + v.bone_weight[1]) << "vertex " << i;
        ASSERT_LT(std::max(v.bone_id[0], v.bone_id[1]), bone_count) << "vertex " << i;
        // Two influences meet only across a joint.
        ASSERT_TRUE(related(v.bone_id[0], v.bone_id[1]))
            << "vertex " << i << ": bones " << int(v.bone_id[0]) << " and " << int(v.bone_id[1]);
        const int vertex_side = std::abs(v.position.x) < 0.03f ? 0 : (v.position.x > 0.f ? 1 : -1);
        for (int k = 0; k < 2; ++k) {
            if (v.bone_weight[k] == 0) continue;
            const int b = v.bone_id[k];
            // Nothing on the left follows a bone of the right, and no bone reaches far.
            ASSERT_TRUE(vertex_side == 0 || side(b) == 0 || side(b) == vertex_side)
                << "vertex " << i << " at x = " << v.position.x << " follows bone " << b
                << " of the other side";
            ASSERT_LT(distance_to_bone(b, v.position), 0.3f)
                << "vertex " << i << " is driven by the far-away bone " << b;
        }
    }
}

TEST_P(Assets, TheModelsPosesAreUnitQuaternionsForEveryBone) {
    const model& m = assets();
    ASSERT_EQ(static_cast<std::size_t>(expected().poses), m.poses.size());
    for (std::size_t p = 0; p < m.poses.size(); ++p) {
        ASSERT_EQ(m.bones.size(), m.poses[p].size()) << "pose " << p;
        for (std::size_t b = 0; b < m.poses[p].size(); ++b) {
            const bone_pose& x = m.poses[p][b];
            SCOPED_TRACE("pose " + std::to_string(p) + ", bone " + std::to_string(b));
            EXPECT_NEAR(1.0, glm::length(glm::dquat(x.rotation)), 1e-6);
            EXPECT_TRUE(std::isfinite(x.scale) && x.scale > 0.5f && x.scale < 2.f);
            EXPECT_TRUE(finite(x.translation));
        }
    }
}

// The typical mistake of each stage must show: a missing scale, lerp or nlerp instead of slerp, a slerp
// without the shortest-path sign check, a root that is not copied.
TEST_P(Assets, PosesExerciseScaleLargeTurnsSignFlipsAndTheRoot) {
    const model& m = assets();
    const int pose_count = static_cast<int>(m.poses.size());
    bool scaled = false, negative_dot = false;
    double largest_turn = 0.0;
    for (int p = 0; p < pose_count; ++p) {
        const pose& a = m.poses[static_cast<std::size_t>(p)];
        const pose& b = m.poses[static_cast<std::size_t>(next_pose(m, p))];
        for (std::size_t i = 0; i < a.size(); ++i) {
            scaled = scaled || std::abs(a[i].scale - 1.f) > 0.1f;
            negative_dot = negative_dot || dot(a[i].rotation, b[i].rotation) < -0.1f;
            largest_turn = std::max(largest_turn, rotation_angle_degrees(a[i].rotation, b[i].rotation));
        }
    }
    EXPECT_TRUE(scaled) << "no bone is scaled by more than 10% in any pose";
    EXPECT_GE(largest_turn, 90.0) << "no bone turns by 90 degrees or more between consecutive poses";
    EXPECT_TRUE(negative_dot) << "no consecutive poses store quaternions with a negative dot product";

    double root_moves = 0.0, root_turns = 0.0;
    for (int p = 0; p < pose_count; ++p)
        for (int q = 0; q < pose_count; ++q) {
            const bone_pose& a = m.poses[static_cast<std::size_t>(p)][0];
            const bone_pose& b = m.poses[static_cast<std::size_t>(q)][0];
            root_moves =
                std::max(root_moves, static_cast<double>(glm::length(a.translation - b.translation)));
            root_turns = std::max(root_turns, rotation_angle_degrees(a.rotation, b.rotation));
        }
    EXPECT_GT(root_moves, 0.05) << "the root bone's translation hardly changes";
    EXPECT_GT(root_turns, 30.0) << "the root bone hardly turns";
}

// A pose turns each bone about its own rest joint, so a child's joint goes exactly where its parent
// takes that point: the limbs stay connected whatever the pose.
TEST_P(Assets, ChildJointsStayAttachedToTheirParentsInEveryPose) {
    const model& m = assets();
    for (std::size_t p = 0; p < m.poses.size(); ++p) {
        const std::vector<bone_pose> g = global_transforms(m, m.poses[p]);
        for (std::size_t i = 1; i < m.bones.size(); ++i) {
            const glm::vec3 joint = m.bones[i].offset;
            const glm::vec3 by_child = apply(g[i], joint);
            const glm::vec3 by_parent = apply(g[static_cast<std::size_t>(m.bones[i].parent_id)], joint);
            EXPECT_LT(glm::length(by_child - by_parent), 1e-4f) << "pose " << p << ", bone " << i;
        }
    }
}

// Between two poses, interpolated as the slides say (slerp the rotations, mix scales and translations),
// the joints drift apart, because a pose's translation is not linear in its rotation. The poses are
// made so that this stays small; a pose swinging a limb far would tear it off mid-way.
TEST_P(Assets, JointsStayNearlyAttachedHalfwayBetweenPoses) {
    const model& m = assets();
    for (int p = 0; p < static_cast<int>(m.poses.size()); ++p) {
        const pose& a = m.poses[static_cast<std::size_t>(p)];
        const pose& b = m.poses[static_cast<std::size_t>(next_pose(m, p))];
        pose halfway(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            halfway[i].rotation = glm::slerp(a[i].rotation, b[i].rotation, 0.5f);
            halfway[i].scale = glm::mix(a[i].scale, b[i].scale, 0.5f);
            halfway[i].translation = glm::mix(a[i].translation, b[i].translation, 0.5f);
        }
        const std::vector<bone_pose> g = global_transforms(m, halfway);
        for (std::size_t i = 1; i < m.bones.size(); ++i) {
            const glm::vec3 joint = m.bones[i].offset;
            const float drift = glm::length(apply(g[i], joint) -
                                            apply(g[static_cast<std::size_t>(m.bones[i].parent_id)], joint));
            EXPECT_LT(drift, 0.035f) << "between poses " << p << " and " << next_pose(m, p) << ", bone " << i;
        }
    }
}

// Posed by linear blend skinning, the dancer neither sinks into the floor nor floats above it.
TEST_P(Assets, DancerKeepsAFootOnTheFloorInEveryPose) {
    const model& m = assets();
    for (std::size_t p = 0; p < m.poses.size(); ++p) {
        const std::vector<bone_pose> g = global_transforms(m, m.poses[p]);
        float lowest = 1e9f;
        for (const vertex& v : m.skin.vertices) {
            glm::vec3 posed(0.f);
            for (int k = 0; k < 2; ++k)
                posed += (v.bone_weight[k] / 255.f) * apply(g[v.bone_id[k]], v.position);
            lowest = std::min(lowest, posed.z);
        }
        EXPECT_NEAR(0.0f, lowest, 0.02f) << "pose " << p;
    }
}

INSTANTIATE_TEST_SUITE_P(Models, Assets, testing::ValuesIn(cases),
                         [](const testing::TestParamInfo<model_case>& info) { return info.param.name; });

} // namespace
