// Stage 3. Skinning in the shader: the student's skinning.vert on every vertex of the model,
// captured by transform feedback, with the reference's bone transforms uploaded by the grader.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <functional>
#include <optional>

namespace grader {
namespace {

// The share of the stage's points for the positions; the normals get the rest.
constexpr double position_share = 0.6;

struct skinned {
    glm::vec3 position, normal;
};
using frame = std::vector<skinned>;

// Not the app's matrix alone: a translation and a turn that no skinning mistake can hide behind.
glm::mat4 test_model_matrix() {
    return glm::rotate(glm::translate(glm::mat4(1.f), {0.3f, -0.2f, 0.5f}), glm::radians(-90.f),
                       glm::vec3(1, 0, 0));
}

std::vector<frame> read_frames(const std::string& payload, std::size_t sets, std::size_t vertices) {
    wire_reader in(payload);
    if (in.u32() != sets || in.u32() != vertices) throw wire_error(tr("wrong counts in the reply"));
    std::vector<frame> result(sets, frame(vertices));
    for (frame& f : result)
        for (skinned& v : f) {
            v.position = in.vec3(), v.normal = in.vec3();
            // The fragment shader normalises what it gets: a shader that leaves that to it is right.
            if (const float length = glm::length(v.normal); length > 0.f) v.normal /= length;
        }
    in.expect_end();
    return result;
}

// How a shader may skin: each piece (what one bone does to a point or a normal, how the two bones
// are weighed, where `model` comes in) done right, or in one of the ways students get it wrong.
// Positions and normals are explained separately: a mistake in one never hides behind the other.
// Each piece's `name` says it in the report language (a function, since the language is chosen at
// start-up); nothing for the right way.
using words = std::string (*)();
std::string nothing() {
    return {};
}

struct way {
    words name;
    glm::vec3 (*move)(const bone_pose& b, const glm::vec3& v);
};

// The rotation a shader applies when it takes bone_rotation (w, x, y, z) for (x, y, z, w): its
// "w" is z, its axis part (w, x, y).
glm::quat misread(const glm::quat& q) {
    return glm::quat(q.z, q.w, q.x, q.y);
}

const std::vector<way> point_ways{
    {nothing, [](const bone_pose& b, const glm::vec3& p) { return apply(b, p); }},
    {[] { return tr("the scale is ignored"); },
     [](const bone_pose& b, const glm::vec3& p) { return b.rotation * p + b.translation; }},
    {[] { return tr("the translation is missing"); },
     [](const bone_pose& b, const glm::vec3& p) { return apply_to_direction(b, p); }},
    {[] { return tr("the rotation is missing"); },
     [](const bone_pose& b, const glm::vec3& p) { return b.scale * p + b.translation; }},
    {[] { return tr("scaled after translating: scale * (rotate(q, p) + translation)"); },
     [](const bone_pose& b, const glm::vec3& p) { return b.scale * (b.rotation * p + b.translation); }},
    {[] { return tr("translated before rotating: scale * rotate(q, p + translation)"); },
     [](const bone_pose& b, const glm::vec3& p) { return b.scale * (b.rotation * (p + b.translation)); }},
    {[] {
         return tr("rotated the other way (the conjugate quaternion): bone_rotation is (w, x, y, z) and "
                   "rotate(q, v) already turns v by q");
     },
     [](const bone_pose& b, const glm::vec3& p) {
         return b.scale * (glm::conjugate(b.rotation) * p) + b.translation;
     }},
    {[] {
         return tr("the quaternion is read as (x, y, z, w): bone_rotation holds (w, x, y, z), so its .x is w "
                   "and .yzw the axis part, as rotate() takes it");
     },
     [](const bone_pose& b, const glm::vec3& p) {
         return b.scale * (misread(b.rotation) * p) + b.translation;
     }},
};

const std::vector<way> normal_ways{
    {nothing, [](const bone_pose& b, const glm::vec3& n) { return apply_to_direction(b, n); }},
    {[] {
         return tr("normals rotated without the bone's scale: where two bones of different scale meet, the "
                   "blend tilts; use bone_scale * rotate(bone_rotation, normal) as for positions, without "
                   "the translation");
     },
     [](const bone_pose& b, const glm::vec3& n) { return b.rotation * n; }},
    {[] {
         return tr("translation applied to normals: a normal is a direction, so use only scale and rotation "
                   "for it");
     },
     [](const bone_pose& b, const glm::vec3& n) { return apply(b, n); }},
    {[] { return tr("normals not skinned: they stay as in the rest pose; rotate them with the bones too"); },
     [](const bone_pose&, const glm::vec3& n) { return n; }},
    {[] { return tr("normals rotated the other way (the conjugate quaternion)"); },
     [](const bone_pose& b, const glm::vec3& n) { return b.scale * (glm::conjugate(b.rotation) * n); }},
    {[] { return tr("normals rotated by the quaternion read as (x, y, z, w)"); },
     [](const bone_pose& b, const glm::vec3& n) { return b.scale * (misread(b.rotation) * n); }},
};

// The same mistake in a bone's maths, as point_ways and normal_ways number it: a shader that
// makes it for both gets the one name.
const std::vector<std::pair<std::size_t, std::size_t>> same_way{{1, 1}, {6, 4}, {7, 5}};

struct weighing {
    words name;
    glm::vec2 (*weights)(glm::vec2 w);
};

// The weighing by 255 again: its English says "normalised", which the report has always taken for
// naming the normals (names_its_part).
constexpr std::size_t divided_again = 5;

const std::vector<weighing> weighings{
    {nothing, [](glm::vec2 w) { return w; }},
    {[] {
         return tr("one bone only: the second bone in in_bone_id.y and the weights in in_bone_weight are not "
                   "used");
     },
     [](glm::vec2) { return glm::vec2(1, 0); }},
    {[] { return tr("the weights are ignored: weigh each bone's result with in_bone_weight"); },
     [](glm::vec2) { return glm::vec2(0.5f); }},
    {[] { return tr("the weights are swapped: in_bone_weight.x goes with in_bone_id.x"); },
     [](glm::vec2 w) { return glm::vec2(w.y, w.x); }},
    {[] { return tr("the second bone is left out: add in_bone_weight.y times the second bone's result"); },
     [](glm::vec2 w) { return glm::vec2(w.x, 0); }},
    {[] {
         return tr("the weights are divided by 255 again: in_bone_weight is already normalised to [0, 1]");
     },
     [](glm::vec2 w) { return w / 255.f; }},
    {[] { return tr("the first weight is used for both bones: in_bone_weight.y goes with in_bone_id.y"); },
     [](glm::vec2 w) { return glm::vec2(w.x, w.x); }},
    {[] { return tr("the second weight is used for both bones: in_bone_weight.x goes with in_bone_id.x"); },
     [](glm::vec2 w) { return glm::vec2(w.y, w.y); }},
};

enum class model_place { after, missing, before };
const std::vector<std::pair<model_place, words>> point_model_places{
    {model_place::after, nothing},
    {model_place::missing,
     [] { return tr("the model matrix is missing: apply `model` after the skeletal transforms"); }},
    {model_place::before,
     [] { return tr("the model matrix is applied in the wrong place: first the bones, then `model`"); }},
};
const std::vector<std::pair<model_place, words>> normal_model_places{
    {model_place::after, nothing},
    {model_place::missing,
     [] { return tr("the model matrix is missing: apply mat3(model) after the skeletal transforms"); }},
    {model_place::before,
     [] { return tr("the model matrix is applied in the wrong place: first the bones, then mat3(model)"); }},
};

struct skinning_rule {
    std::size_t way = 0, weighing = 0, place = 0; // indices into the lists above
    bool right() const { return way == 0 && weighing == 0 && place == 0; }
};

// What a shader skinning by `rule` outputs for vertex `v`: its position, or its normal.
glm::vec3 skin_vertex(const vertex& v, const std::vector<bone_pose>& bones, const glm::mat4& model_matrix,
                      skinning_rule rule, bool normal) {
    const way& how = (normal ? normal_ways : point_ways)[rule.way];
    const model_place place = (normal ? normal_model_places : point_model_places)[rule.place].first;
    const glm::vec3 input = normal ? v.normal : v.position;
    const glm::vec3 rest = place != model_place::before ? input
                           : normal                     ? glm::mat3(model_matrix) * input
                                                        : glm::vec3(model_matrix * glm::vec4(input, 1.f));
    const glm::vec2 w =
        weighings[rule.weighing].weights({v.bone_weight[0] / 255.f, v.bone_weight[1] / 255.f});
    const glm::vec3 sum =
        w.x * how.move(bones[v.bone_id[0]], rest) + w.y * how.move(bones[v.bone_id[1]], rest);
    if (normal) {
        const glm::vec3 n = place == model_place::after ? glm::mat3(model_matrix) * sum : sum;
        return glm::normalize(n); // compared after normalising, as the shader's last line does
    }
    return place == model_place::after ? glm::vec3(model_matrix * glm::vec4(sum, 1.f)) : sum;
}

// Index of the first vertex of `got` whose position (or normal) is out of tolerance, or -1.
int first_wrong(const frame& want, const frame& got, bool normal, float tol) {
    for (std::size_t i = 0; i < want.size(); ++i) {
        const glm::vec3 a = normal ? want[i].normal : want[i].position,
                        b = normal ? got[i].normal : got[i].position;
        if (!(glm::length(a - b) <= tol)) return static_cast<int>(i);
    }
    return -1;
}

// Each vertex's largest distance from the reference's position (part 0) or normal (part 1) over
// the frames.
std::vector<worst_case> worst_vertices(const grading_context& context, const std::vector<frame>& want,
                                       const std::vector<frame>& got, int part, const float* tol) {
    std::vector<worst_case> all;
    const std::vector<vertex>& vertices = context.human.skin.vertices;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        double largest = 0;
        std::size_t at = 0;
        for (std::size_t k = 0; k < got.size(); ++k) {
            const glm::vec3 a = part == 1 ? want[k][i].normal : want[k][i].position,
                            b = part == 1 ? got[k][i].normal : got[k][i].position;
            const double d = glm::length(a - b);
            if (!(d <= largest)) largest = d, at = k;
            if (std::isnan(largest)) break;
        }
        const std::string index = std::to_string(i), first = std::to_string(vertices[i].bone_id[0]),
                          second = std::to_string(vertices[i].bone_id[1]),
                          which = test_pose_name(context, at);
        all.push_back(
            {part == 1
                 ? tr("normal of vertex {0} (bones {1}, {2}), worst in {3}", {index, first, second, which})
                 : tr("position of vertex {0} (bones {1}, {2}), worst in {3}", {index, first, second, which}),
             largest});
    }
    return worst_cases(std::move(all), tol[part]);
}

// Whether a shader skinning by `rule` gives every position (or normal) the student's gave.
bool rule_fits(const model& m, const std::vector<std::vector<bone_pose>>& globals,
               const std::vector<frame>& got, const glm::mat4& model_matrix, skinning_rule rule, bool normal,
               float tol) {
    for (std::size_t f = 0; f < got.size(); ++f)
        for (std::size_t i = 0; i < got[f].size(); ++i) {
            const glm::vec3 want = skin_vertex(m.skin.vertices[i], globals[f], model_matrix, rule, normal);
            if (!(glm::length(want - (normal ? got[f][i].normal : got[f][i].position)) <= tol)) return false;
        }
    return true;
}

// The wrong rule that explains every position (or normal) the student's shader gave, if one does.
// Normalised normals cannot tell some weighings apart ((w.x, 0) from (1, 0)): `prefer` (the rule
// found for the positions) is tried first, so that one mistake gets one name.
std::optional<skinning_rule> rule_taken(const model& m, const std::vector<std::vector<bone_pose>>& globals,
                                        const std::vector<frame>& got, const glm::mat4& model_matrix,
                                        bool normal, float tol,
                                        std::optional<skinning_rule> prefer = std::nullopt) {
    const std::size_t ways = (normal ? normal_ways : point_ways).size(),
                      places = (normal ? normal_model_places : point_model_places).size();
    if (prefer && prefer->place < places)
        for (std::size_t w = 0; w < ways; ++w) {
            const skinning_rule rule{w, prefer->weighing, prefer->place};
            if (!rule.right() && rule_fits(m, globals, got, model_matrix, rule, normal, tol)) return rule;
        }
    for (std::size_t w = 0; w < ways; ++w)
        for (std::size_t k = 0; k < weighings.size(); ++k)
            for (std::size_t p = 0; p < places; ++p) {
                const skinning_rule rule{w, k, p};
                if (rule.right()) continue; // known to be wrong: the caller asks only then
                if (rule_fits(m, globals, got, model_matrix, rule, normal, tol)) return rule;
            }
    return std::nullopt;
}

// The rule's wrong pieces in words, joined: "one bone only: ...".
std::string rule_text(skinning_rule rule, bool normal) {
    std::string text;
    for (const words piece :
         {(normal ? normal_ways : point_ways)[rule.way].name, weighings[rule.weighing].name,
          (normal ? normal_model_places : point_model_places)[rule.place].second}) {
        const std::string said = piece();
        if (!said.empty()) text = text.empty() ? said : tr("{0}; and {1}", {text, said});
    }
    return text;
}

// Whether rule_text(rule, normal) already says which part it is about: every wrong way for normals
// names them ("normals rotated ...", "translation applied to normals").
bool names_its_part(skinning_rule rule, bool normal) {
    return normal && (rule.way != 0 || rule.weighing == divided_again);
}

// One mistake that shows in positions and normals alike gets its one name.
std::string shared_mistake(const skinning_rule& p, const skinning_rule& n) {
    const bool placed_right = p.place == 0 && n.place == 0,
               weighed_right = p.weighing == 0 && n.weighing == 0;
    // The scale ignored shows in the normals only where two bones of different scale meet.
    if (p.way == 1 && (n.way == 0 || n.way == 1) && placed_right && weighed_right)
        return tr("the scale is ignored: a bone maps p to bone_scale * rotate(bone_rotation, p) + "
                  "bone_translation");
    for (const auto& [point, normal] : same_way)
        if (p.way == point && n.way == normal && placed_right && weighed_right)
            return point_ways[point].name();
    if (p.way == 0 && n.way == 0 && p.weighing == n.weighing && p.weighing != 0 && p.place == 0 &&
        n.place == 0)
        return weighings[p.weighing].name();
    if (p.way == 0 && n.way == 0 && p.weighing == 0 && n.weighing == 0 && p.place == 1 && n.place == 1)
        return point_model_places[1].second();
    // Moved before the bones, `model` turns the normals the same way whether or not it comes again.
    if (p.way == 0 && n.way == 0 && p.weighing == 0 && n.weighing == 0 && p.place == 2 && n.place != 1)
        return point_model_places[2].second();
    return {};
}

} // namespace

check_result check_stage3(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals) {
    check_result result = start_check(context, "stage3", tr("Stage 3. Skinning in the shader"));
    const glm::mat4 model_matrix = test_model_matrix();
    fw::byte_writer request;
    for (int i = 0; i < 16; ++i) request.f32(glm::value_ptr(model_matrix)[i]);
    request.u32(static_cast<std::uint32_t>(reference_globals.size()));
    for (const auto& g : reference_globals) put_bone_poses(request, g);

    const std::size_t vertices = context.human.skin.vertices.size();
    const task_reply expected_reply = context.reference.run(task::skinning, request.data());
    if (!expected_reply.ok)
        throw grader_error(tr("the reference failed stage 3: {0}", {expected_reply.problem}));
    const std::vector<frame> expected =
        read_frames(expected_reply.payload, reference_globals.size(), vertices);

    const task_reply reply = context.student_shader.run(task::skinning, request.data());
    if (!reply.ok) {
        if (reply.status == reply_status::shader_error) {
            result.outcome = verdict::fail;
            result.diagnosis = tr("the shader does not compile or link");
            result.details = log_lines(reply.problem, 8);
            return result;
        }
        return errored(result, reply);
    }
    std::vector<frame> got;
    try {
        got = read_frames(reply.payload, reference_globals.size(), vertices);
    } catch (const wire_error& e) {
        return errored(result, reply, tr("sent a malformed reply: {0}", {e.what()}));
    }

    const float tol[2] = {context.config.tolerance.vertex_position, context.config.tolerance.vertex_normal};
    // The first wrong vertex and its frame, for positions and for normals.
    std::pair<int, std::size_t> wrong[2] = {{-1, 0}, {-1, 0}};
    for (int part = 0; part < 2; ++part)
        for (std::size_t k = 0; k < expected.size() && wrong[part].first < 0; ++k)
            wrong[part] = {first_wrong(expected[k], got[k], part == 1, tol[part]), k};
    if (wrong[0].first < 0 && wrong[1].first < 0) return passed(result);

    // The skeleton's shader passes the rest pose through `model`: the identity transforms' output.
    const std::vector<bone_pose> identity(max_bones);
    bool unskinned = true;
    for (std::size_t j = 0; j < got.size() && unskinned; ++j)
        for (std::size_t i = 0; i < vertices && unskinned; ++i)
            for (int part = 0; part < 2 && unskinned; ++part) {
                const glm::vec3 rest =
                    skin_vertex(context.human.skin.vertices[i], identity, model_matrix, {}, part == 1);
                unskinned =
                    glm::length(rest - (part == 1 ? got[j][i].normal : got[j][i].position)) <= tol[part];
            }
    if (unskinned)
        return failed(result, verdict::not_implemented,
                      tr("not implemented yet: the vertices stay in the rest pose"), {});

    // Which way of skinning explains what the shader gave, for each part that is wrong.
    std::optional<skinning_rule> rule[2];
    for (int part = 0; part < 2; ++part)
        rule[part] = wrong[part].first < 0
                         ? skinning_rule{}
                         : rule_taken(context.human, reference_globals, got, model_matrix, part == 1,
                                      2 * tol[part], part == 1 ? rule[0] : std::nullopt);
    std::string diagnosis;
    if (rule[0] && rule[1]) diagnosis = shared_mistake(*rule[0], *rule[1]);
    if (diagnosis.empty()) {
        const auto said = [&](int part) {
            return rule[part] ? rule_text(*rule[part], part == 1) : tr("they differ from the reference's");
        };
        // A mistake in one part is named first; that the other part is right comes last.
        const auto named = [&](int part) {
            if (rule[part] && names_its_part(*rule[part], part == 1)) return said(part);
            return part == 1 ? tr("normals: {0}", {said(part)}) : tr("positions: {0}", {said(part)});
        };
        if (wrong[0].first < 0)
            diagnosis = tr("{0}; the positions are right", {named(1)});
        else if (wrong[1].first < 0)
            diagnosis = tr("{0}; the normals are right", {named(0)});
        else
            diagnosis = tr("positions: {0}; normals: {1}", {said(0), said(1)});
    }

    std::vector<std::string> details;
    for (int part = 0; part < 2; ++part) {
        const auto [v, k] = wrong[part];
        if (v < 0) continue;
        const vertex& input = context.human.skin.vertices[v];
        const std::string which = test_pose_name(context, k);
        const glm::vec3 want = part == 1 ? expected[k][v].normal : expected[k][v].position,
                        seen = part == 1 ? got[k][v].normal : got[k][v].position;
        const std::string index = std::to_string(v), first = std::to_string(input.bone_id[0]),
                          second = std::to_string(input.bone_id[1]),
                          first_weight = std::to_string(input.bone_weight[0]),
                          second_weight = std::to_string(input.bone_weight[1]),
                          compared = expected_got(want, seen);
        if (part == 1) {
            details.push_back(
                tr("first wrong normal: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(tr("normal: {0}", {compared}));
        } else {
            details.push_back(
                tr("first wrong position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(tr("position: {0}", {compared}));
        }
    }
    details.push_back(
        tr("tolerance: {0} for positions, {1} for unit normals", {number(tol[0]), number(tol[1])}));
    failed(result, verdict::fail, diagnosis, details);
    result.worst = worst_vertices(context, expected, got, wrong[0].first >= 0 ? 0 : 1, tol);
    // Positions carry most of the picture; normals only its shading.
    result.points = result.max_points * ((wrong[0].first < 0 ? position_share : 0) +
                                         (wrong[1].first < 0 ? 1 - position_share : 0));
    return result;
}

} // namespace grader
