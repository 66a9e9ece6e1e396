#include "make_human.hpp"

#include "body_sdf.hpp"
#include "lattice.hpp"
#include "marching_cubes.hpp"
#include "poses.hpp"
#include "skeleton.hpp"
#include "skin_weights.hpp"

model make_human() {
    using namespace human;
    const skeleton_layout skeleton = build_skeleton();
    const body_sdf body(skeleton);
    const surface_mesh surface =
        polygonise(make_body_lattice(skeleton), [&](const glm::dvec3& p) { return body.distance(p); });

    model m;
    m.skin.indices = surface.indices;
    m.skin.vertices.resize(surface.positions.size());
    for (std::size_t i = 0; i < surface.positions.size(); ++i) {
        m.skin.vertices[i].position = glm::vec3(surface.positions[i]);
        m.skin.vertices[i].normal = glm::vec3(body.normal(surface.positions[i]));
    }
    assign_skin_weights(skeleton, surface.positions, m.skin.vertices);

    for (const bone_def& b : skeleton.bones) {
        bone out;
        out.parent_id = b.parent;
        out.offset = glm::vec3(b.joint);
        m.bones.push_back(out);
    }
    m.poses = make_poses(skeleton);
    return m;
}
