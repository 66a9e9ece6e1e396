// Stage 1's ways of composing a pose: how a bone's computed transform may be made from its parent's
// (a) and its own from the pose (b), right or in one of the ways students get it wrong, each part
// of the transform on its own. The numbering is stage1_static_pose.cpp's, which names each way.

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

namespace grader {
namespace {

using globals = std::vector<bone_pose>;

struct composition_rule {
    std::size_t parent = 0, rotation = 0, scale = 0, translation = 0;
};

bone_pose combine(const bone_pose& a, const bone_pose& b, const composition_rule& rule) {
    bone_pose r;
    r.rotation = rule.rotation == 0   ? a.rotation * b.rotation
                 : rule.rotation == 1 ? b.rotation * a.rotation
                                      : b.rotation;
    r.scale = rule.scale == 0 ? a.scale * b.scale : rule.scale == 1 ? b.scale : 1.f;
    switch (rule.translation) {
    case 0:
        r.translation = a.scale * (a.rotation * b.translation) + a.translation;
        break;
    case 1:
        r.translation = a.rotation * b.translation + a.translation;
        break;
    case 2:
        r.translation = a.scale * b.translation + a.translation;
        break;
    case 3:
        r.translation = b.translation + a.translation;
        break;
    case 4:
        r.translation = a.scale * (a.rotation * b.translation);
        break;
    case 5:
        r.translation = b.translation;
        break;
    default:
        r.translation = b.scale * (b.rotation * a.translation) + b.translation;
        break;
    }
    return r;
}

globals compose_by(const std::vector<bone>& bones, const pose& local, const composition_rule& rule) {
    globals g(bones.size());
    for (std::size_t i = 0; i < bones.size(); ++i) {
        bone_pose own = local[i];
        if (rule.scale == 2) own.scale = 1.f;
        const int parent = bones[i].parent_id;
        if (parent < 0) {
            g[i] = rule.parent == 3 ? bone_pose{} : own;
            continue;
        }
        bone_pose up = rule.parent == 1 ? local[parent] : rule.parent == 2 ? g[i - 1] : g[parent];
        if (rule.scale == 2) up.scale = 1.f;
        g[i] = combine(up, own, rule);
    }
    return g;
}

} // namespace

// The rotation and scale of a composed bone depend on the parent's source, the rotation and the
// scale ways only, and the translation on all four: each is sent once for what it depends on,
// which keeps the golden data small. Rotation and scale for each (parent, rotation, scale), in that
// order, then the translations for each (parent, rotation, scale, translation).
std::string composition_ways_reply(const model& human, const std::string& request) {
    wire_reader in(request);
    std::vector<pose> poses(in.u32());
    for (pose& p : poses) p = in.poses(4096);
    in.expect_end();
    fw::byte_writer out;
    out.u32(static_cast<std::uint32_t>(poses.size())),
        out.u32(static_cast<std::uint32_t>(human.bones.size()));
    std::vector<std::vector<globals>> composed; // by rule, in the order below
    for (std::size_t p = 0; p < parent_source_count; ++p)
        for (std::size_t r = 0; r < rotation_way_count; ++r)
            for (std::size_t s = 0; s < scale_way_count; ++s)
                for (std::size_t t = 0; t < translation_way_count; ++t) {
                    std::vector<globals> all;
                    for (const pose& local : poses)
                        all.push_back(compose_by(human.bones, local, {p, r, s, t}));
                    composed.push_back(std::move(all));
                }
    for (std::size_t rule = 0; rule < composed.size(); rule += translation_way_count)
        for (const globals& g : composed[rule])
            for (const bone_pose& b : g) out.quat_wxyz(b.rotation), out.f32(b.scale);
    for (const std::vector<globals>& all : composed)
        for (const globals& g : all)
            for (const bone_pose& b : g) out.vec3(b.translation);
    return out.data();
}

} // namespace grader
