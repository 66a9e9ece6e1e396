// Stage 6 (bonus). Dual-quaternion skinning: the student's skinning_dq.vert alone, captured by
// transform feedback at the vertices between two bones, with the grader's bone uniforms, against
// the reference's skinning_dq.vert. Graded like stage 3 (gl_Position, the world position and the
// normal apart) and only where the config gives it points. A wrong output is named by the way of
// skinning that gives it (checks/mistake_models.hpp: the mistake models' answers at a few vertices).

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/mistake_models.hpp"
#include "checks/skinning_capture.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <algorithm>
#include <array>
#include <optional>

namespace grader {
namespace {

constexpr int drawn = 0, world = 1, normals = 2, outputs = 3;
// As stage 3's: what is drawn, the world position the lighting uses, and the normals.
constexpr double share[outputs] = {0.45, 0.15, 0.40};

using words = std::string (*)();

// Each way's words for a student, in dq_point_ways' and dq_normal_ways' order (mistake_models.hpp);
// the right way (0) has none. A mistake that shows in positions and normals alike has one text.
std::string no_shortest_path() {
    return tr(
        "the two bones' dual quaternions are blended without choosing the shorter way: q and -q are the "
        "same rotation, so where dot(real0, real1) < 0 negate the second bone's weight (or its dual "
        "quaternion) before adding");
}
std::string not_normalised() {
    return tr("the blend is not normalised: divide both parts by the length of the blended real part");
}
std::string linear_blend_words() {
    return tr("this is linear blend skinning (stage 3's way), not dual quaternions: blend the bones' dual "
              "quaternions, then move the vertex by the blend");
}

const std::array<words, dq_point_way_count> point_ways{
    nullptr,
    no_shortest_path,
    not_normalised,
    [] {
        return tr(
            "only the real part is normalised: divide the dual part by the same length, or the translation "
            "comes out scaled");
    },
    [] {
        return tr(
            "the translation is half what it should be: it is 2 * dual * conjugate(real), with the dual "
            "part 0.5 * (0, bone_translation) * bone_rotation");
    },
    [] {
        return tr(
            "the translation is twice what it should be: the dual part is 0.5 * (0, bone_translation) * "
            "bone_rotation, and the translation 2 * dual * conjugate(real)");
    },
    [] {
        return tr("the translation has the wrong sign: it is 2 * dual * conjugate(real), whose x, y, z are "
                  "2 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz))");
    },
    [] {
        return tr("the dual part is made from the translation alone: it is 0.5 * (0, bone_translation) * "
                  "bone_rotation, the translation multiplied by the rotation");
    },
    [] {
        return tr(
            "the dual part's product is in the wrong order: 0.5 * (0, bone_translation) * bone_rotation, "
            "the translation first (the other order turns the translation by the bone's rotation)");
    },
    [] {
        return tr("bone_scale is left out: scale the position by the two bones' bone_scale, weighed, before "
                  "the rotation");
    },
    [] {
        return tr(
            "the scale is applied after the rotation and translation: scale the position first, then move "
            "it by the dual quaternion");
    },
    linear_blend_words,
};

const std::array<words, dq_normal_way_count> normal_ways{
    nullptr,
    no_shortest_path,
    not_normalised,
    [] {
        return tr("translation applied to normals: a normal is a direction, so move it by the rotation only");
    },
    [] {
        return tr("normals not skinned: they stay as in the rest pose; rotate them by the blend's real part");
    },
    linear_blend_words,
};
// The normal ways whose words name the normals themselves: said without "normals: " before them.
constexpr std::size_t normals_translated = 3, normals_not_skinned = 4;

// The vertices graded: those between two bones, where dual quaternions differ from the linear
// blend; every one in the hidden checks, an even spread of at most public_vertex_count in the public.
constexpr std::size_t public_vertex_count = 400, searched_vertex_count = 32;
constexpr int least_weight = 26; // of 255: a tenth

std::vector<std::uint32_t> graded_vertices(const std::vector<vertex>& vertices, bool every_vertex) {
    std::vector<std::uint32_t> between;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const vertex& v = vertices[i];
        if (every_vertex ||
            (v.bone_id[0] != v.bone_id[1] && std::min(v.bone_weight[0], v.bone_weight[1]) >= least_weight))
            between.push_back(static_cast<std::uint32_t>(i));
    }
    if (between.empty()) return graded_vertices(vertices, true); // a rig without blended vertices
    if (every_vertex || between.size() <= public_vertex_count) return between;
    std::vector<std::uint32_t> spread;
    for (std::size_t k = 0; k < public_vertex_count; ++k)
        spread.push_back(between[k * between.size() / public_vertex_count]);
    return spread;
}

// The bones' transforms to skin with: the reference's compositions, with every odd bone's rotation
// negated. q and -q are the same rotation (stage 3 cannot tell them apart), so a right shader gives
// the same; but now the two bones of many vertices have real parts with a negative dot product,
// and a blend that does not choose the shorter way shows.
std::vector<std::vector<bone_pose>> signed_sets(const std::vector<std::vector<bone_pose>>& globals) {
    std::vector<std::vector<bone_pose>> sets = globals;
    for (auto& set : sets)
        for (std::size_t b = 1; b < set.size(); b += 2) set[b].rotation = -set[b].rotation;
    return sets;
}

glm::vec3 output_of(const skinned& v, int part) {
    return part == normals ? v.normal : v.position;
}

// The first graded vertex whose output `part` is out of tolerance in some set: {set, vertex}.
std::optional<std::pair<std::size_t, std::size_t>>
first_wrong(const std::vector<frame>& want, const std::vector<frame>& got, int part, float tol) {
    for (std::size_t k = 0; k < want.size(); ++k)
        for (std::size_t i = 0; i < want[k].size(); ++i) {
            const float d = part == drawn
                                ? glm::length(want[k][i].clip - got[k][i].clip)
                                : glm::length(output_of(want[k][i], part) - output_of(got[k][i], part));
            if (!(d <= tol)) return std::pair{k, i};
        }
    return std::nullopt;
}

// The mistake models' outputs at the searched vertices: [set][vertex] point ways, then normal ways.
struct way_outputs {
    std::vector<std::vector<std::array<glm::vec3, dq_point_way_count>>> points;
    std::vector<std::vector<std::array<glm::vec3, dq_normal_way_count>>> normals;
};

way_outputs ask_ways(const grading_context& context, const test_matrices& m,
                     const std::vector<std::uint32_t>& searched,
                     const std::vector<std::vector<bone_pose>>& sets) {
    const task_reply reply = context.reference.run(dq_skinning_ways, skinning_request(m, searched, sets));
    if (!reply.ok) throw grader_error(tr("the grader's mistake models failed: {0}", {reply.problem}));
    wire_reader in(reply.payload);
    if (in.u32() != sets.size() || in.u32() != searched.size())
        throw wire_error("wrong counts in the mistake models' reply");
    way_outputs ways;
    ways.points.resize(sets.size(), std::vector<std::array<glm::vec3, dq_point_way_count>>(searched.size()));
    ways.normals.resize(sets.size(),
                        std::vector<std::array<glm::vec3, dq_normal_way_count>>(searched.size()));
    for (std::size_t k = 0; k < sets.size(); ++k)
        for (std::size_t i = 0; i < searched.size(); ++i) {
            for (glm::vec3& p : ways.points[k][i]) p = in.vec3();
            for (glm::vec3& n : ways.normals[k][i]) n = in.vec3();
        }
    in.expect_end();
    return ways;
}

// The way (1 and on) whose output `part` the student's shader gave at every searched vertex in
// every set, or 0 for none.
std::size_t way_taken(const way_outputs& ways, const std::vector<frame>& got,
                      const std::vector<std::size_t>& at, int part, float tol) {
    const std::size_t count = part == normals ? dq_normal_way_count : dq_point_way_count;
    for (std::size_t way = 1; way < count; ++way) {
        bool fits = true;
        for (std::size_t k = 0; k < got.size() && fits; ++k)
            for (std::size_t i = 0; i < at.size() && fits; ++i) {
                const glm::vec3 want = part == normals ? ways.normals[k][i][way] : ways.points[k][i][way];
                fits = glm::length(want - output_of(got[k][at[i]], part)) <= tol;
            }
        if (fits) return way;
    }
    return 0;
}

} // namespace

check_result check_stage6(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals) {
    check_result result = start_check(context, "stage6", tr("Stage 6 (bonus). Dual quaternions"));
    result.bonus = true;
    result.max_points = context.config.bonus.at("stage6");
    const test_matrices matrices = test_camera();
    const std::vector<vertex>& vertices = context.human.skin.vertices;
    const std::vector<std::uint32_t> graded = graded_vertices(vertices, context.config.hidden_inputs);
    const std::vector<std::vector<bone_pose>> sets = signed_sets(reference_globals);
    const std::string request = skinning_request(matrices, graded, sets);

    const task_reply expected_reply = context.reference.run(reference_dq_skinning, request);
    if (!expected_reply.ok)
        throw grader_error(tr("the reference failed stage 6: {0}", {expected_reply.problem}));
    const std::vector<frame> expected =
        read_frames(expected_reply.payload, sets.size(), graded.size()).frames;
    // Where the mistake models are tried: an even spread of the graded vertices. Asked whatever the
    // student handed in (as stage 3's), so that the reference's grading records them for the kit.
    std::vector<std::size_t> searched_at;
    std::vector<std::uint32_t> searched;
    const std::size_t n = std::min(searched_vertex_count, graded.size());
    for (std::size_t k = 0; k < n; ++k) searched_at.push_back(k * graded.size() / n);
    for (const std::size_t at : searched_at) searched.push_back(graded[at]);
    const way_outputs ways = ask_ways(context, matrices, searched, sets);

    if (!context.student_dq_shader)
        return failed(result, verdict::not_implemented,
                      tr("not handed in: the submission has no {0}", {dq_shader_file}), {});
    const std::optional<captured> student =
        capture_student_shader(*context.student_dq_shader, request, sets.size(), graded.size(), result);
    if (!student) return result;
    const captured& got = *student;

    const float tol[outputs] = {context.config.tolerance.vertex_position,
                                context.config.tolerance.vertex_position,
                                context.config.tolerance.vertex_normal};
    std::optional<std::pair<std::size_t, std::size_t>> wrong[outputs];
    bool right[outputs];
    for (int part = 0; part < outputs; ++part) {
        wrong[part] = first_wrong(expected, got.frames, part, tol[part]);
        right[part] = !wrong[part] && (part != drawn || got.drawn);
    }
    if (right[drawn] && right[world] && right[normals]) return passed(result);

    // The skeleton's shader passes the rest pose through `model`.
    bool unskinned = true;
    for (std::size_t k = 0; k < got.frames.size() && unskinned; ++k)
        for (std::size_t i = 0; i < graded.size() && unskinned; ++i) {
            const skinned rest = rest_pose_of(vertices[graded[i]], matrices);
            unskinned = glm::length(rest.position - got.frames[k][i].position) <= tol[world] &&
                        glm::length(rest.normal - got.frames[k][i].normal) <= tol[normals];
        }
    if (unskinned)
        return failed(result, verdict::not_implemented,
                      tr("not implemented yet: the vertices stay in the rest pose"), {});

    const std::size_t point_way =
        right[world] ? 0 : way_taken(ways, got.frames, searched_at, world, 2 * tol[world]);
    const std::size_t normal_way =
        right[normals] ? 0 : way_taken(ways, got.frames, searched_at, normals, 2 * tol[normals]);
    std::vector<std::string> parts;
    const bool one_mistake = point_way && normal_way && point_ways[point_way] == normal_ways[normal_way];
    if (one_mistake) parts.push_back(point_ways[point_way]());
    if (!right[world] && !one_mistake)
        parts.push_back(tr("positions: {0}",
                           {point_way ? point_ways[point_way]() : tr("they differ from the reference's")}));
    if (!right[normals] && !one_mistake)
        parts.push_back(normal_way == normals_translated || normal_way == normals_not_skinned
                            ? normal_ways[normal_way]()
                            : tr("normals: {0}", {normal_way ? normal_ways[normal_way]()
                                                             : tr("they differ from the reference's")}));
    if (right[world] && !right[drawn])
        parts.push_back(got.drawn
                            ? tr("gl_Position (what is drawn): it differs from the reference's, though the "
                                 "position is right: gl_Position = projection * view * vec4(position, 1.0)")
                            : tr("gl_Position (what is drawn): it is never written, so nothing is drawn: end "
                                 "main() with gl_Position = projection * view * vec4(position, 1.0)"));
    std::string diagnosis;
    for (const std::string& part : parts)
        diagnosis = diagnosis.empty() ? part : tr("{0}; {1}", {diagnosis, part});

    std::vector<std::string> details;
    for (int part : {world, normals}) {
        if (!wrong[part]) continue;
        const auto [k, i] = *wrong[part];
        const vertex& v = vertices[graded[i]];
        const std::string index = std::to_string(graded[i]), first = std::to_string(v.bone_id[0]),
                          second = std::to_string(v.bone_id[1]),
                          first_weight = std::to_string(v.bone_weight[0]),
                          second_weight = std::to_string(v.bone_weight[1]),
                          which = test_pose_name(context, k);
        if (part == world) {
            details.push_back(
                tr("first wrong position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(
                tr("position: {0}", {expected_got(expected[k][i].position, got.frames[k][i].position)}));
        } else {
            details.push_back(
                tr("first wrong normal: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(
                tr("normal: {0}", {expected_got(expected[k][i].normal, got.frames[k][i].normal)}));
        }
    }
    details.push_back(tr("tolerance: {0} for positions and gl_Position, {1} for unit normals",
                         {number(tol[world]), number(tol[normals])}));
    failed(result, verdict::fail, diagnosis, details);
    result.points = 0;
    for (int part = 0; part < outputs; ++part)
        if (right[part]) result.points += result.max_points * share[part];
    return result;
}

} // namespace grader
