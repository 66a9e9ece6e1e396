#include "make_human.hpp"

#include "body_sdf.hpp"
#include "body_warp.hpp"
#include "lattice.hpp"
#include "marching_cubes.hpp"
#include "poses.hpp"
#include "skeleton.hpp"
#include "skin_weights.hpp"

model make_human(const human::body_plan& plan) {
    using namespace human;
    skeleton_layout skeleton = build_skeleton(plan);
    const body_sdf body(skeleton);
    const surface_mesh surface =
        polygonise(make_body_lattice(skeleton, plan), [&](const glm::dvec3& p) { return body.distance(p); });

    model m;
    m.skin.indices = surface.indices;
    m.skin.vertices.resize(surface.positions.size());
    // Weighted on the standard body, whose bones and flesh are where the weights' distances expect.
    assign_skin_weights(skeleton, surface.positions, m.skin.vertices);
    const body_warp warp(plan);
    for (std::size_t i = 0; i < surface.positions.size(); ++i) {
        const glm::dvec3& p = surface.positions[i];
        vertex& v = m.skin.vertices[i];
        if (warp.identity()) {
            v.position = glm::vec3(p);
            v.normal = glm::vec3(body.normal(p));
        } else {
            v.position = glm::vec3(warp.point(p));
            v.normal = glm::vec3(warp.normal(p, body.normal(p)));
        }
    }
    warp.apply(skeleton);

    for (const bone_def& b : skeleton.bones) {
        bone out;
        out.parent_id = b.parent;
        out.offset = glm::vec3(b.joint);
        m.bones.push_back(out);
    }
    m.poses = make_poses(skeleton, plan.pose_count);
    return m;
}
