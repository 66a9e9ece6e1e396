#include "skin_weights.hpp"

#include "detmath.hpp"

#include <algorithm>
#include <cmath>

// Each bone attracts the flesh around its segment, with distances measured in units of the limb's
// thickness there, so a thick trunk bone and a thin finger bone compete fairly. The nearest bone
// always drives the vertex; the second influence may only be its parent or one of its children, so
// nothing on the left hand can follow the right arm, and at a joint the two bones that meet there
// share the flesh, half and half on the joint itself.

namespace human {
namespace {

// The weight falls off as (distance / thickness) to this power: at one thickness past a joint the bone
// on the far side keeps a few per cent, which spreads a bend over about the limb's width. Past two
// thicknesses it fades out completely, so that no bone keeps a trace of influence far away.
constexpr int falloff_power = 8;
constexpr double fade_start = 1.5, fade_end = 2.0;

double relative_distance(const bone_def& b, const glm::dvec3& p) {
    const glm::dvec3 seg = b.weight_to - b.weight_from;
    double t = glm::dot(p - b.weight_from, seg) / glm::dot(seg, seg);
    t = std::clamp(t, 0.0, 1.0);
    const double radius = b.joint_radius + (b.tail_radius - b.joint_radius) * t;
    return glm::length(p - (b.weight_from + t * seg)) / radius;
}

double influence(double relative) {
    const double r = std::max(relative, 1e-3);
    double power = 1.0;
    for (int i = 0; i < falloff_power; ++i) power *= r;
    return (1.0 - smoothstep(fade_start, fade_end, r)) / power;
}

} // namespace

void assign_skin_weights(const skeleton_layout& skel, const std::vector<glm::dvec3>& positions,
                         std::vector<vertex>& vertices) {
    const int bone_count = static_cast<int>(skel.bones.size());
    std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(bone_count));
    for (int b = 0; b < bone_count; ++b) {
        if (skel.bones[b].parent >= 0) neighbours[b].push_back(skel.bones[b].parent);
        for (int c : skel.children(b)) neighbours[b].push_back(c);
    }

    std::vector<double> distance(static_cast<std::size_t>(bone_count));
    for (std::size_t v = 0; v < positions.size(); ++v) {
        int nearest = 0;
        for (int b = 0; b < bone_count; ++b) {
            distance[b] = relative_distance(skel.bones[b], positions[v]);
            if (distance[b] < distance[nearest]) nearest = b;
        }
        // The two strongest neighbours. Weights are taken relative to the third strongest, so that the
        // second influence has faded to zero wherever it hands over to another bone: the weights stay
        // continuous although only two are kept.
        int second = -1;
        double w2 = 0.0, w3 = 0.0;
        for (int n : neighbours[nearest]) {
            const double w = influence(distance[n]);
            if (second < 0 || w > w2) {
                w3 = std::max(w3, w2);
                second = n, w2 = w;
            } else {
                w3 = std::max(w3, w);
            }
        }
        const double w1 = influence(distance[nearest]) - w3;
        w2 -= w3;
        // Flesh farther than the fade from every bone still follows its nearest one.
        const double share = w1 + w2 > 0.0 ? w1 / (w1 + w2) : 1.0;
        const int first_weight = static_cast<int>(std::floor(255.0 * share + 0.5));
        vertex& out = vertices[v];
        out.bone_id = {static_cast<std::uint8_t>(nearest),
                       static_cast<std::uint8_t>(second < 0 ? nearest : second)};
        out.bone_weight = {static_cast<std::uint8_t>(first_weight),
                           static_cast<std::uint8_t>(255 - first_weight)};
    }
}

} // namespace human
