// Stage 1. Static pose: compose_pose on the model's poses and on random ones. A wrong result is
// explained, where it can be, by the way of composing that gives it, part by part.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/mistake_models.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <cmath>

namespace grader {
namespace {

using globals = std::vector<bone_pose>;

// How a bone's computed transform may be made from its parent's (a) and its own from the pose (b),
// right or in one of the ways students get it wrong; each part of the transform on its own. Each
// list holds what the report says of each way (in the report language), empty for the right way.
std::vector<std::string> parent_sources() {
    return {
        "",
        tr("the parent's transform is taken from the pose (pose[parent]), not its computed one "
           "(result[parent]): the chain stops one level up"),
        tr("the previous bone (result[i - 1]) is used, not the parent (bones[i].parent_id)"),
        tr("the root is not copied from the pose: it stays the identity; a bone with parent_id == -1 takes "
           "pose[i]"),
    };
}
std::vector<std::string> rotation_ways() {
    return {"", tr("the rotations are multiplied in the wrong order: parent * local, not local * parent"),
            tr("the parent's rotation is not applied")};
}
std::vector<std::string> scale_ways() {
    return {"", tr("the parent's scale is not applied"),
            tr("the scale is ignored when composing: bone_pose's operator* multiplies the scales too")};
}
std::vector<std::string> translation_ways() {
    return {
        "",
        tr("the parent's scale is not applied to the translation: a * b moves by a.scale * "
           "rotate(a.rotation, b.translation) + a.translation"),
        tr("the translation is not rotated by the parent"),
        tr("the translation is neither rotated nor scaled by the parent"),
        tr("the parent's translation is not added"),
        tr("the parent's translation is not applied (only the bone's own)"),
        tr("the translations are composed the wrong way round: the child's transform is applied to the "
           "parent's translation"),
    };
}

struct composition_rule {
    std::size_t parent = 0, rotation = 0, scale = 0, translation = 0;
};

// Every way's composition of the diagnosis poses, as the mistake models sent it
// (composition_ways in checks/mistake_models.hpp): rotation and scale by (parent, rotation, scale),
// translation by the whole rule, each then by pose and bone.
struct composition_table {
    std::size_t poses = 0, bones = 0;
    std::vector<glm::quat> rotation;
    std::vector<float> scale;
    std::vector<glm::vec3> translation;

    globals composed(const composition_rule& r, std::size_t pose) const {
        const std::size_t linear = (r.parent * rotation_way_count + r.rotation) * scale_way_count + r.scale,
                          whole = linear * translation_way_count + r.translation;
        globals g(bones);
        for (std::size_t b = 0; b < bones; ++b) {
            const std::size_t at = pose * bones + b;
            g[b] = {rotation[linear * poses * bones + at], scale[linear * poses * bones + at],
                    translation[whole * poses * bones + at]};
        }
        return g;
    }
};

// Names the rule's wrong parts; the mistakes with a name of their own first.
std::string rule_text(const composition_rule& r) {
    if (r.parent == 0 && r.rotation == 1 && r.scale == 0 && r.translation == 6)
        return tr("the parent is multiplied on the wrong side: use result[parent] * pose[i], not pose[i] * "
                  "result[parent]");
    if (r.parent == 0 && r.rotation == 2 && r.scale == 1 && r.translation == 5)
        return tr("no hierarchy: each bone keeps its own transform from the pose; multiply it on the left by "
                  "the parent's computed transform");
    std::string text;
    for (const std::string& part : {parent_sources()[r.parent], rotation_ways()[r.rotation],
                                    scale_ways()[r.scale], translation_ways()[r.translation]})
        if (!part.empty()) text += (text.empty() ? "" : "; ") + part;
    return text;
}

// The wrong rule that gives the student's results for every pose, if one does; the one with
// the fewest wrong parts.
std::string composition_diagnosis(const composition_table& table, const std::vector<std::size_t>& sample,
                                  const std::vector<globals>& got, float tolerance) {
    std::string best;
    int fewest = 5;
    const std::size_t parents = parent_sources().size(), rotations = rotation_ways().size(),
                      scales = scale_ways().size(), translations = translation_ways().size();
    for (std::size_t p = 0; p < parents; ++p)
        for (std::size_t r = 0; r < rotations; ++r)
            for (std::size_t s = 0; s < scales; ++s)
                for (std::size_t t = 0; t < translations; ++t) {
                    const int wrong = (p != 0) + (r != 0) + (s != 0) + (t != 0);
                    if (wrong == 0 || wrong >= fewest) continue;
                    const composition_rule rule{p, r, s, t};
                    bool fits = true;
                    for (std::size_t j = 0; j < sample.size() && fits; ++j)
                        fits = largest_difference(table.composed(rule, j), got[sample[j]]) <= tolerance;
                    if (fits) best = rule_text(rule), fewest = wrong;
                }
    return best;
}

bool finite(const bone_pose& p) {
    const glm::quat& q = p.rotation;
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
           std::isfinite(p.scale) && std::isfinite(p.translation.x) && std::isfinite(p.translation.y) &&
           std::isfinite(p.translation.z);
}

std::vector<globals> read_globals(const std::string& payload, std::size_t count) {
    wire_reader in(payload);
    std::vector<globals> result(in.u32());
    for (globals& g : result) g = in.poses(4096);
    in.expect_end();
    if (result.size() != count) throw wire_error(tr("wrong number of poses in the reply"));
    return result;
}

bool all_identity(const std::vector<globals>& got) {
    for (const globals& g : got)
        if (largest_difference(g, globals(g.size())) > 1e-6f) return false;
    return true;
}

// The same result whatever the pose: the student composes one fixed pose, not the one given.
std::string fixed_pose_diagnosis(const std::vector<globals>& got, const std::vector<globals>& right,
                                 float tolerance) {
    for (std::size_t k = 1; k < got.size(); ++k)
        if (largest_difference(got[k], got[0]) > tolerance) return {};
    for (std::size_t k = 0; k < right.size(); ++k)
        if (largest_difference(got[0], right[k]) <= tolerance)
            return tr("always uses poses[{0}]: compose the pose passed in as `pose` instead",
                      {std::to_string(k)});
    return tr("gives the same transforms whatever pose it is given: compose the pose passed in as `pose`");
}

std::string compose_request(const std::vector<pose>& poses) {
    fw::byte_writer request;
    request.u32(static_cast<std::uint32_t>(poses.size()));
    for (const pose& p : poses) put_bone_poses(request, p);
    return request.data();
}

// The poses a wrong way of composing is looked for in: the model's first and two random ones (the
// random ones scale some bones). The mistake models' outputs for these only are in the golden data.
std::vector<std::size_t> diagnosis_poses(const grading_context& context, std::size_t count) {
    std::vector<std::size_t> sample{0};
    for (std::size_t k = context.human.poses.size(); k < count && sample.size() < 3; ++k) sample.push_back(k);
    return sample;
}

composition_table ask_compositions(const grading_context& context, const std::vector<pose>& poses,
                                   const std::vector<std::size_t>& sample) {
    std::vector<pose> asked;
    for (std::size_t k : sample) asked.push_back(poses[k]);
    const task_reply reply = context.reference.run(composition_ways, compose_request(asked));
    if (!reply.ok) throw grader_error(tr("the grader's mistake models failed: {0}", {reply.problem}));
    wire_reader in(reply.payload);
    composition_table table;
    table.poses = in.u32(), table.bones = in.u32();
    const std::size_t linear = parent_source_count * rotation_way_count * scale_way_count,
                      each = table.poses * table.bones;
    if (table.poses != asked.size() || table.bones != context.human.bones.size())
        throw wire_error("wrong counts in the mistake models' reply");
    for (std::size_t i = 0; i < linear * each; ++i)
        table.rotation.push_back(in.quat_wxyz()), table.scale.push_back(in.f32());
    for (std::size_t i = 0; i < linear * translation_way_count * each; ++i)
        table.translation.push_back(in.vec3());
    in.expect_end();
    return table;
}

// Each bone's largest difference over the poses, where the student sent one transform per bone.
std::vector<worst_case> worst_bones(const grading_context& context, const std::vector<globals>& want,
                                    const std::vector<globals>& got) {
    const std::vector<bone>& bones = context.human.bones;
    std::vector<worst_case> all;
    for (std::size_t b = 0; b < bones.size(); ++b) {
        double largest = 0;
        std::size_t at = 0;
        for (std::size_t k = 0; k < got.size(); ++k) {
            if (got[k].size() != bones.size()) continue;
            const double d = matrix_difference(want[k][b], got[k][b]);
            if (!(d <= largest)) largest = d, at = k; // a NaN is kept
            if (std::isnan(largest)) break;
        }
        all.push_back(
            {tr("bone {0} (parent {1}), worst in {2}",
                {std::to_string(b), std::to_string(bones[b].parent_id), test_pose_name(context, at)}),
             largest});
    }
    return worst_cases(std::move(all), context.config.tolerance.bone_matrix);
}

} // namespace

std::vector<globals> reference_compositions(const grading_context& context) {
    const std::vector<pose> poses = test_poses(context);
    const task_reply reply = context.reference.run(task::compose, compose_request(poses));
    if (!reply.ok) throw grader_error(tr("the reference failed stage 1: {0}", {reply.problem}));
    return read_globals(reply.payload, poses.size());
}

check_result check_stage1(const grading_context& context, const std::vector<globals>& reference_globals) {
    check_result result = start_check(context, "stage1", tr("Stage 1. Static pose"));
    const std::vector<pose> poses = test_poses(context);
    const std::string request = compose_request(poses);
    const std::vector<std::size_t> sample = diagnosis_poses(context, poses.size());
    // Asked whatever the student did, so that grading the reference records the answers.
    const composition_table ways = ask_compositions(context, poses, sample);
    const task_reply reply = context.student.run(task::compose, request);
    if (!reply.ok) return errored(result, reply);
    std::vector<globals> got;
    try {
        got = read_globals(reply.payload, poses.size());
    } catch (const wire_error& e) {
        return errored(result, reply, tr("sent a malformed reply: {0}", {e.what()}));
    }

    const float tolerance = context.config.tolerance.bone_matrix;
    const std::vector<bone>& bones = context.human.bones;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const int bone = first_difference(reference_globals[k], got[k], tolerance);
        if (bone < 0) continue;
        if (all_identity(got)) return failed(result, verdict::not_implemented, tr("not implemented yet"), {});
        std::vector<std::string> details;
        const std::string which = test_pose_name(context, k);
        if (got[k].size() != bones.size()) {
            // The English says "transforms" and "bones" whatever the count, as it always has.
            const std::string transforms = plural(static_cast<long long>(got[k].size()),
                                                  "{0} transforms|{0} transforms"),
                              for_bones =
                                  plural(static_cast<long long>(bones.size()), "for {0} bones|for {0} bones");
            return failed(result, verdict::fail,
                          tr("returns {0} {1}: one per bone is expected (is a bone count written into the "
                             "code? use bones.size())",
                             {transforms, for_bones}),
                          {tr("first seen with {0}", {which})});
        }
        details.push_back(tr("first wrong: {0}, bone {1} (parent {2})",
                             {which, std::to_string(bone), std::to_string(bones[bone].parent_id)}));
        for (const std::string& line :
             describe_difference(reference_globals[k][bone], got[k][bone], tolerance))
            details.push_back(line);
        details.push_back(tr("tolerance: {0} on each entry of the bone's 4x4 matrix", {number(tolerance)}));
        std::string diagnosis;
        if (!finite(got[k][bone]))
            diagnosis =
                tr("bone {0} holds a number that is not finite (NaN or infinity): look for a division "
                   "by zero, or a sqrt or acos of a value out of range",
                   {std::to_string(bone)});
        if (diagnosis.empty()) diagnosis = fixed_pose_diagnosis(got, reference_globals, tolerance);
        if (diagnosis.empty()) diagnosis = composition_diagnosis(ways, sample, got, tolerance);
        if (diagnosis.empty()) diagnosis = tr("the composed transforms differ from the reference's");
        result.worst = worst_bones(context, reference_globals, got);
        return failed(result, verdict::fail, diagnosis, details);
    }
    return passed(result);
}

} // namespace grader
