// Stage 1. Static pose: compose_pose on the model's six poses and on random ones.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "runner/wire.hpp"

#include <functional>

namespace grader {
namespace {

using globals = std::vector<bone_pose>;
using composer = std::function<globals(const std::vector<bone>&, const pose&)>;

// Composition with a chosen way of combining parent and child: the known mistakes differ here.
composer chain(std::function<bone_pose(const bone_pose& parent, const bone_pose& local)> combine) {
    return [combine](const std::vector<bone>& bones, const pose& local) {
        globals g(bones.size());
        for (std::size_t i = 0; i < bones.size(); ++i)
            g[i] = bones[i].parent_id < 0 ? local[i] : combine(g[bones[i].parent_id], local[i]);
        return g;
    };
}

bone_pose without_scale(const bone_pose& a, const bone_pose& b) {
    return {a.rotation * b.rotation, 1.f, a.rotation * b.translation + a.translation};
}

struct mistake {
    const char* diagnosis;
    composer predict;
};

const std::vector<mistake>& known_mistakes() {
    static const std::vector<mistake> list{
        {"the parent is multiplied on the wrong side: use result[parent] * pose[i], not pose[i] * "
         "result[parent]",
         chain([](const bone_pose& parent, const bone_pose& local) { return local * parent; })},
        {"no hierarchy: each bone keeps its own transform from the pose; multiply it on the left by the "
         "parent's "
         "computed transform",
         chain([](const bone_pose&, const bone_pose& local) { return local; })},
        {"the scale is ignored when composing: bone_pose's operator* multiplies the scales too",
         [](const std::vector<bone>& bones, const pose& local) {
             pose unscaled = local;
             for (bone_pose& p : unscaled) p.scale = 1.f;
             return chain(without_scale)(bones, unscaled);
         }},
    };
    return list;
}

std::vector<globals> read_globals(const std::string& payload, std::size_t count) {
    wire_reader in(payload);
    std::vector<globals> result(in.u32());
    for (globals& g : result) g = in.poses(4096);
    in.expect_end();
    if (result.size() != count) throw wire_error("wrong number of poses in the reply");
    return result;
}

bool all_identity(const std::vector<globals>& got) {
    for (const globals& g : got)
        if (largest_difference(g, globals(g.size())) > 1e-6f) return false;
    return true;
}

// The same result whatever the pose: the student composes one fixed pose, not the one given.
std::string fixed_pose_diagnosis(const std::vector<globals>& got, const std::vector<pose>& poses,
                                 const std::vector<bone>& bones, float tolerance) {
    for (std::size_t k = 1; k < got.size(); ++k)
        if (largest_difference(got[k], got[0]) > tolerance) return {};
    for (std::size_t k = 0; k < poses.size(); ++k)
        if (largest_difference(got[0], chain(std::multiplies<>())(bones, poses[k])) <= tolerance)
            return "always uses poses[" + std::to_string(k) +
                   "]: compose the pose passed in as `pose` instead";
    return "gives the same transforms whatever pose it is given: compose the pose passed in as `pose`";
}

std::string compose_request(const std::vector<pose>& poses) {
    fw::byte_writer request;
    request.u32(static_cast<std::uint32_t>(poses.size()));
    for (const pose& p : poses) put_bone_poses(request, p);
    return request.data();
}

} // namespace

std::vector<globals> reference_compositions(const grading_context& context) {
    const std::vector<pose> poses = test_poses(context);
    const task_reply reply = context.reference.run(task::compose, compose_request(poses));
    if (!reply.ok) throw grader_error("the reference failed stage 1: " + reply.problem);
    return read_globals(reply.payload, poses.size());
}

check_result check_stage1(const grading_context& context, const std::vector<globals>& reference_globals) {
    check_result result = start_check(context, "stage1", "Stage 1. Static pose");
    const std::vector<pose> poses = test_poses(context);
    const std::string request = compose_request(poses);
    const task_reply reply = context.student.run(task::compose, request);
    if (!reply.ok) return errored(result, reply);
    std::vector<globals> got;
    try {
        got = read_globals(reply.payload, poses.size());
    } catch (const wire_error& e) {
        return errored(result, reply, std::string("sent a malformed reply: ") + e.what());
    }

    const float tolerance = context.config.tolerance.bone_matrix;
    const std::vector<bone>& bones = context.human.bones;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const int bone = first_difference(reference_globals[k], got[k], tolerance);
        if (bone < 0) continue;
        if (all_identity(got)) return failed(result, verdict::not_implemented, "not implemented yet", {});
        std::vector<std::string> details;
        const std::string which =
            k < 6 ? "poses[" + std::to_string(k) + "]" : "random pose " + std::to_string(k - 5);
        if (got[k].size() != bones.size()) {
            return failed(result, verdict::fail,
                          "returns " + std::to_string(got[k].size()) + " transforms for " +
                              std::to_string(bones.size()) + " bones: one per bone is expected",
                          {"first seen with " + which});
        }
        details.push_back("first wrong: " + which + ", bone " + std::to_string(bone) + " (parent " +
                          std::to_string(bones[bone].parent_id) + ")");
        for (const std::string& line :
             describe_difference(reference_globals[k][bone], got[k][bone], tolerance))
            details.push_back(line);
        details.push_back("tolerance: " + number(tolerance) + " on each entry of the bone's 4x4 matrix");
        std::string diagnosis = fixed_pose_diagnosis(got, poses, bones, tolerance);
        for (const mistake& m : known_mistakes()) {
            if (!diagnosis.empty()) break;
            bool matches = true;
            for (std::size_t j = 0; j < poses.size() && matches; ++j)
                matches = largest_difference(m.predict(bones, poses[j]), got[j]) <= tolerance;
            if (matches) diagnosis = m.diagnosis;
        }
        if (diagnosis.empty()) diagnosis = "the composed transforms differ from the reference's";
        return failed(result, verdict::fail, diagnosis, details);
    }
    return passed(result);
}

} // namespace grader
