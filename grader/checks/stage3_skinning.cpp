// Stage 3. Skinning in the shader: the student's skinning.vert on the model's vertices (every one in
// the hidden checks, a sample in the public ones), captured by transform feedback, with the
// reference's bone transforms uploaded by the grader. Its three outputs are judged apart:
// gl_Position, the world position and the normal. A wrong output is explained by the skinning rule
// that gives it, tried on a few vertices with the mistake models' moves of them by each bone
// (checks/mistake_models.hpp): this file weighs them, applies `model` and the camera, and names.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/mistake_models.hpp"
#include "checks/skinning_capture.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <set>

namespace grader {
namespace {

// The three outputs of a vertex, judged apart: gl_Position is what is drawn; the world-space
// `position` is what the fragment shader lights with (the rim, the highlight), so a shader that
// computes the two apart can get either wrong alone; and `normal`.
constexpr int drawn = 0, world = 1, normals = 2, outputs = 3;

// The shares of the stage's points: what is drawn carries most of the positions' share, the
// world position its smaller rest; the normals shade the whole picture.
constexpr double share[outputs] = {0.45, 0.15, 0.40};

// An output as a 4-vector, to compare: a world position or a normal with w = 0.
glm::vec4 output_of(const skinned& v, int part) {
    return part == drawn ? v.clip : glm::vec4(part == world ? v.position : v.normal, 0.f);
}

// How a shader may skin: each piece (what one bone does to a point or a normal, how the two bones
// are weighed, where `model` comes in, and for gl_Position the camera) done right, or in one of the
// ways students get it wrong. Each output is explained separately: a mistake in one never hides
// behind another. Each piece's name says it in the report language (a function, since the
// language is chosen at start-up); nothing for the right way.
using words = std::string (*)();
std::string nothing() {
    return {};
}

// What one bone does to a point, each way a shader may do it (mistake_models.hpp numbers them;
// grader/instructor_only/ has their code).
const std::array<words, point_skinning_way_count> point_ways{
    nothing,
    [] { return tr("the scale is ignored"); },
    [] { return tr("the translation is missing"); },
    [] { return tr("the rotation is missing"); },
    [] { return tr("scaled after translating: scale * (rotate(q, p) + translation)"); },
    [] { return tr("translated before rotating: scale * rotate(q, p + translation)"); },
    [] {
        return tr("rotated the other way (the conjugate quaternion): bone_rotation is (w, x, y, z) and "
                  "rotate(q, v) already turns v by q");
    },
    [] {
        return tr("the quaternion is read as (x, y, z, w): bone_rotation holds (w, x, y, z), so its .x is w "
                  "and .yzw the axis part, as rotate() takes it");
    },
    // Weighed, the two bones' in_position is in_position again: the weights sum to 1.
    [] { return tr("not skinned: in_position is used as it is, without the bones' transforms"); },
};

// The same for a normal: first the ways that move it by each bone, then those that move it by the
// two bones' matrices (bone_scale * rotation, 3x3) summed with their weights.
constexpr std::size_t normal_way_count = normal_skinning_way_count + blended_normal_way_count;
const std::array<words, normal_way_count> normal_ways{
    nothing,
    [] {
        return tr("normals rotated without the bone's scale (or each bone's normal normalised before the two "
                  "are weighed): where two bones of different scale meet, the blend tilts; use bone_scale * "
                  "rotate(bone_rotation, normal) as for positions, without the translation, and normalise "
                  "only the sum");
    },
    [] {
        return tr("translation applied to normals: a normal is a direction, so use only scale and rotation "
                  "for it");
    },
    [] { return tr("normals not skinned: they stay as in the rest pose; rotate them with the bones too"); },
    [] { return tr("normals rotated the other way (the conjugate quaternion)"); },
    [] { return tr("normals rotated by the quaternion read as (x, y, z, w)"); },
    // The inverse transpose of one bone's bone_scale * R is R / bone_scale: the same direction for
    // that bone alone, but weighed by 1 / bone_scale where the slides weigh by bone_scale. (The
    // inverse transpose of `model`, a turn and a translation, is right: it is mat3(model).)
    [] {
        return tr("normals transformed by each bone's inverse transpose, which divides by the bone's scale: "
                  "where two bones of different scale meet, the blend tilts; the slides transform normals "
                  "as positions, without the translation: bone_scale * rotate(bone_rotation, normal)");
    },
    [] {
        return tr("normals transformed by the inverse of each bone's matrix: it turns them the other way; "
                  "the slides transform normals as positions, without the translation");
    },
    [] {
        return tr("normals transformed by the inverse transpose of the weighed sum of the bones' matrices: "
                  "the slides weigh the bones' normals as positions, without the translation: "
                  "in_bone_weight.x * bone_scale * rotate(bone_rotation, normal) + ...");
    },
    [] {
        return tr("normals transformed by the inverse of the weighed sum of the bones' matrices: the slides "
                  "weigh the bones' normals as positions, without the translation");
    },
};

words way_name(int part, std::size_t way) {
    return part == normals ? normal_ways[way] : point_ways[way];
}

// The same mistake in a bone's maths, as point_ways and normal_ways number it: a shader that
// makes it for both gets the one name.
const std::vector<std::pair<std::size_t, std::size_t>> same_way{{1, 1}, {6, 4}, {7, 5}};

struct weighing {
    words name;
    glm::vec2 (*weights)(glm::vec2 w);
    // Where the translations are weighed otherwise than the rest of each bone's result (added
    // outside the bracket of the weight): their weights. Normals have no translation: such a
    // weighing is never theirs.
    glm::vec2 (*translation_weights)(glm::vec2 w) = nullptr;
};

// The weighing by 255 again: its English says "normalised", which the report has always taken for
// naming the normals (names_its_part).
constexpr std::size_t divided_again = 5;

glm::vec2 as_given(glm::vec2 w) {
    return w;
}

const std::vector<weighing> weighings{
    {nothing, as_given},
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
    {[] {
         return tr("the translations are added without their weights: weigh each bone's whole result, "
                   "in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + bone_translation) + ...");
     },
     as_given, [](glm::vec2) { return glm::vec2(1, 1); }},
    {[] {
         return tr("only the first bone's translation is added, and without its weight: weigh each bone's "
                   "whole result, in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + "
                   "bone_translation) + ...");
     },
     as_given, [](glm::vec2) { return glm::vec2(1, 0); }},
    {[] {
         return tr("the first bone's translation is added without its weight: weigh each bone's whole "
                   "result, translation included");
     },
     as_given, [](glm::vec2 w) { return glm::vec2(1, w.y); }},
    {[] {
         return tr("the second bone's translation is added without its weight: weigh each bone's whole "
                   "result, translation included");
     },
     as_given, [](glm::vec2 w) { return glm::vec2(w.x, 1); }},
    // The other way round: in_bone_weight.x * bone_translation + bone_scale * rotate(...), the weight
    // on the translation alone.
    {[] {
         return tr("only the translations are weighed: the scaled and rotated points are added without their "
                   "weights; weigh each bone's whole result, in_bone_weight.x * (bone_scale * "
                   "rotate(bone_rotation, p) + bone_translation) + ...");
     },
     [](glm::vec2) { return glm::vec2(1, 1); }, as_given},
    {[] {
         return tr("the first bone's scaled and rotated point is added without its weight: weigh each bone's "
                   "whole result, in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + "
                   "bone_translation)");
     },
     [](glm::vec2 w) { return glm::vec2(1, w.y); }, as_given},
    {[] {
         return tr(
             "the second bone's scaled and rotated point is added without its weight: weigh each bone's "
             "whole result, in_bone_weight.y * (bone_scale * rotate(bone_rotation, p) + "
             "bone_translation)");
     },
     [](glm::vec2 w) { return glm::vec2(w.x, 1); }, as_given},
};

enum class model_place { after, missing, before, twice, without_translation, with_translation, inverted };
// The places both lists share come first, in the same order: a rule found for the positions is
// tried for the normals by its index (rule_taken's `prefer`).
const std::vector<std::pair<model_place, words>> point_model_places{
    {model_place::after, nothing},
    {model_place::missing,
     [] { return tr("the model matrix is missing: apply `model` after the skeletal transforms"); }},
    {model_place::before,
     [] { return tr("the model matrix is applied in the wrong place: first the bones, then `model`"); }},
    {model_place::twice,
     [] {
         return tr("the model matrix is applied twice: apply `model` once, after the skeletal transforms");
     }},
    {model_place::without_translation,
     [] {
         return tr("the model matrix's translation is missing: a point is multiplied as vec4(p, 1.0), not "
                   "vec4(p, 0.0)");
     }},
};
const std::vector<std::pair<model_place, words>> normal_model_places{
    {model_place::after, nothing},
    {model_place::missing,
     [] { return tr("the model matrix is missing: apply mat3(model) after the skeletal transforms"); }},
    {model_place::before,
     [] { return tr("the model matrix is applied in the wrong place: first the bones, then mat3(model)"); }},
    {model_place::twice,
     [] {
         return tr(
             "the model matrix is applied twice: apply mat3(model) once, after the skeletal transforms");
     }},
    {model_place::with_translation,
     [] {
         return tr("the model matrix's translation is applied to normals: a normal is a direction; use "
                   "mat3(model), or model * vec4(normal, 0.0)");
     }},
    {model_place::inverted,
     [] {
         return tr("normals turned by the inverse of model's rotation (inverse(model) or transpose(model) "
                   "alone): use mat3(model), or its inverse transpose, transpose(inverse(mat3(model)))");
     }},
};
constexpr std::size_t shared_places = 4; // after, missing, before, twice

// How gl_Position takes the world position to clip space.
struct camera_way {
    words name;
    glm::mat4 (*matrix)(const test_matrices& m);
};
const std::vector<camera_way> cameras{
    {nothing, [](const test_matrices& m) { return m.projection * m.view; }},
    {[] { return tr("the view matrix is missing: gl_Position = projection * view * (the world position)"); },
     [](const test_matrices& m) { return m.projection; }},
    {[] {
         return tr(
             "the projection matrix is missing: gl_Position = projection * view * (the world position)");
     },
     [](const test_matrices& m) { return m.view; }},
    {[] {
         return tr("view and projection are missing: gl_Position = projection * view * (the world position)");
     },
     [](const test_matrices&) { return glm::mat4(1.f); }},
    {[] {
         return tr("view and projection are multiplied in the wrong order: gl_Position = projection * view * "
                   "(the world position)");
     },
     [](const test_matrices& m) { return m.view * m.projection; }},
    // Applied to the world position with w = 0 (a vec4(..., 0.0), or a world vec4 kept from
    // model * vec4(p, 0.0)): projection * view then neither moves nor divides it as a point.
    {[] { return tr("gl_Position is made of a vec4 with w = 0: a point is vec4(position, 1.0)"); },
     [](const test_matrices& m) {
         glm::mat4 without_w(1.f);
         without_w[3][3] = 0.f;
         return m.projection * m.view * without_w;
     }},
};

struct skinning_rule {
    std::size_t way = 0, weighing = 0, place = 0, camera = 0; // indices into the lists above
    bool right() const { return way == 0 && weighing == 0 && place == 0 && camera == 0; }
};

// The weighings that normals can have (a weighing of the translations alone does not show in
// them): the blended ways are asked for at their weights, in this order.
const std::vector<std::size_t>& normal_weighings() {
    static const std::vector<std::size_t> ks = [] {
        std::vector<std::size_t> found;
        for (std::size_t k = 0; k < weighings.size(); ++k)
            if (!weighings[k].translation_weights) found.push_back(k);
        return found;
    }();
    return ks;
}

// What each way of moving a vertex by one bone makes of one vertex in one set of transforms (the
// mistake models' answer, skinning_ways): as given, and with `model` applied first.
struct bone_moves {
    glm::vec3 point[2][point_skinning_way_count][2];   // [model first][way][bone]
    glm::vec3 normal[2][normal_skinning_way_count][2]; // [model first][way][bone]
    // [model first][slot in normal_weighings() * blended_normal_way_count + blended way]
    std::vector<glm::vec3> blended[2];
};

// A vertex's outputs the rules are tried on: its index in the model, and its bone moves in each set.
struct search_vertex {
    std::size_t at; // its place among the vertices graded
    std::vector<bone_moves> sets;
};

glm::vec2 given_weights(const vertex& v) {
    return {v.bone_weight[0] / 255.f, v.bone_weight[1] / 255.f};
}

// What a shader skinning by `rule` outputs for vertex `v` in set `k`, as output_of gives it, from
// the bones' moves of `v` and the set's transforms `bones`.
glm::vec4 skin_vertex(const vertex& v, const bone_moves& moves, const std::vector<bone_pose>& bones,
                      const test_matrices& m, skinning_rule rule, int part) {
    const bool normal = part == normals;
    const model_place place = (normal ? normal_model_places : point_model_places)[rule.place].first;
    const int first = place == model_place::before ? 1 : 0;
    const glm::mat3 turn(m.model);
    const glm::vec2 given = given_weights(v);
    const weighing& weighed = weighings[rule.weighing];
    const glm::vec2 w = weighed.weights(given);
    glm::vec3 sum;
    if (normal && rule.way >= normal_skinning_way_count) {
        const std::vector<std::size_t>& slots = normal_weighings();
        const auto slot =
            static_cast<std::size_t>(std::find(slots.begin(), slots.end(), rule.weighing) - slots.begin());
        sum = moves.blended[first].at(slot * blended_normal_way_count + rule.way - normal_skinning_way_count);
    } else {
        const glm::vec3(&by)[2] = normal ? moves.normal[first][rule.way] : moves.point[first][rule.way];
        sum = w.x * by[0] + w.y * by[1];
    }
    if (!normal && weighed.translation_weights) {
        const glm::vec2 more = weighed.translation_weights(given) - w;
        sum += more.x * bones[v.bone_id[0]].translation + more.y * bones[v.bone_id[1]].translation;
    }
    const auto moved = [&](const glm::vec3& x) {
        return normal ? turn * x : glm::vec3(m.model * glm::vec4(x, 1.f));
    };
    switch (place) {
    case model_place::after:
        sum = moved(sum);
        break;
    case model_place::twice:
        sum = moved(moved(sum));
        break;
    case model_place::without_translation:
        sum = turn * sum;
        break;
    case model_place::with_translation:
        sum = glm::vec3(m.model * glm::vec4(sum, 1.f));
        break;
    case model_place::inverted:
        sum = glm::transpose(turn) * sum;
        break;
    case model_place::missing:
    case model_place::before:
        break;
    }
    // A normal is compared after normalising, as the shader's last line does.
    if (normal) return glm::vec4(glm::normalize(sum), 0.f);
    if (part == world) return glm::vec4(sum, 0.f);
    return cameras[rule.camera].matrix(m) * glm::vec4(sum, 1.f);
}

// What the untouched skeleton's shader outputs for `v`, as output_of gives it.
glm::vec4 rest_pose_output(const vertex& v, const test_matrices& m, int part) {
    return output_of(rest_pose_of(v, m), part);
}

float tolerance_of(const float (&tol)[2], int part) {
    return part == normals ? tol[1] : tol[0];
}

// Index of the first vertex of `got` whose output `part` is out of tolerance, or -1.
int first_wrong(const frame& want, const frame& got, int part, float tol) {
    for (std::size_t i = 0; i < want.size(); ++i)
        if (!(glm::length(output_of(want[i], part) - output_of(got[i], part)) <= tol))
            return static_cast<int>(i);
    return -1;
}

// Whether gl_Position is drawn from the shader's own world position (projection * view *
// vec4(position, 1.0), or the same recomputed): then the two are one answer, right or wrong alike.
bool drawn_from_world(const std::vector<frame>& got, const test_matrices& m, float tol) {
    const glm::mat4 camera = cameras[0].matrix(m);
    for (const frame& f : got)
        for (const skinned& v : f)
            if (!(glm::length(v.clip - camera * glm::vec4(v.position, 1.f)) <= tol)) return false;
    return true;
}

// Each vertex's largest distance from the reference's output `part` over the frames.
std::vector<worst_case> worst_vertices(const grading_context& context,
                                       const std::vector<std::uint32_t>& graded,
                                       const std::vector<frame>& want, const std::vector<frame>& got,
                                       int part, float tol) {
    std::vector<worst_case> all;
    const std::vector<vertex>& vertices = context.human.skin.vertices;
    for (std::size_t i = 0; i < graded.size(); ++i) {
        double largest = 0;
        std::size_t at = 0;
        for (std::size_t k = 0; k < got.size(); ++k) {
            const double d = glm::length(output_of(want[k][i], part) - output_of(got[k][i], part));
            if (!(d <= largest)) largest = d, at = k;
            if (std::isnan(largest)) break;
        }
        const vertex& v = vertices[graded[i]];
        const std::string index = std::to_string(graded[i]), first = std::to_string(v.bone_id[0]),
                          second = std::to_string(v.bone_id[1]), which = test_pose_name(context, at);
        all.push_back({part == normals ? tr("normal of vertex {0} (bones {1}, {2}), worst in {3}",
                                            {index, first, second, which})
                       : part == world ? tr("position of vertex {0} (bones {1}, {2}), worst in {3}",
                                            {index, first, second, which})
                                       : tr("gl_Position of vertex {0} (bones {1}, {2}), worst in {3}",
                                            {index, first, second, which}),
                       largest});
    }
    return worst_cases(std::move(all), tol);
}

// What the rules are tried on: the vertices searched (a few of those graded) and their inputs.
struct search_inputs {
    const std::vector<vertex>& vertices;      // the model's
    const std::vector<std::uint32_t>& graded; // the indices of the vertices graded, in their order
    const std::vector<search_vertex>& searched;
    const std::vector<std::vector<bone_pose>>& globals; // the sets of transforms
    const test_matrices& m;
};

// Whether a shader skinning by `rule` gives the searched vertices' outputs `part` the student's gave.
bool rule_fits(const search_inputs& in, const std::vector<frame>& got, skinning_rule rule, int part,
               float tol) {
    for (std::size_t f = 0; f < got.size(); ++f)
        for (const search_vertex& s : in.searched) {
            const glm::vec4 want =
                skin_vertex(in.vertices[in.graded[s.at]], s.sets[f], in.globals[f], in.m, rule, part);
            if (!(glm::length(want - output_of(got[f][s.at], part)) <= tol)) return false;
        }
    return true;
}

// The wrong rule that explains every output `part` the student's shader gave, if one does.
// Normalised normals cannot tell some weighings apart ((w.x, 0) from (1, 0)): `prefer` (the rule
// found for the positions) is tried first, so that one mistake gets one name.
std::optional<skinning_rule> rule_taken(const search_inputs& in, const std::vector<frame>& got, int part,
                                        float tol, std::optional<skinning_rule> prefer = std::nullopt) {
    const bool normal = part == normals;
    const std::size_t ways = normal ? normal_ways.size() : point_ways.size(),
                      places = (normal ? normal_model_places : point_model_places).size(),
                      camera_ways = part == drawn ? cameras.size() : 1;
    // A weighing of the translations alone does not show in normals.
    const auto weighs_this = [&](std::size_t k) { return !(normal && weighings[k].translation_weights); };
    if (prefer && prefer->place < shared_places && weighs_this(prefer->weighing))
        for (std::size_t w = 0; w < ways; ++w) {
            const skinning_rule rule{w, prefer->weighing, prefer->place, 0};
            if (!rule.right() && rule_fits(in, got, rule, part, tol)) return rule;
        }
    for (std::size_t w = 0; w < ways; ++w)
        for (std::size_t k = 0; k < weighings.size(); ++k)
            for (std::size_t p = 0; p < places; ++p)
                for (std::size_t c = 0; c < camera_ways; ++c) {
                    const skinning_rule rule{w, k, p, c};
                    if (rule.right() || !weighs_this(k)) continue; // right: the caller asks only when wrong
                    if (rule_fits(in, got, rule, part, tol)) return rule;
                }
    return std::nullopt;
}

// The rule's wrong pieces in words, joined: "one bone only: ...".
std::string rule_text(skinning_rule rule, int part) {
    const bool normal = part == normals;
    std::string text;
    for (const words piece : {way_name(part, rule.way), weighings[rule.weighing].name,
                              (normal ? normal_model_places : point_model_places)[rule.place].second,
                              cameras[rule.camera].name}) {
        const std::string said = piece();
        if (!said.empty()) text = text.empty() ? said : tr("{0}; and {1}", {text, said});
    }
    return text;
}

// Whether rule_text(rule, part) already says which output it is about: every wrong way for normals
// names them ("normals rotated ...", "translation applied to normals"), as do the places of
// `model` that only normals have.
bool names_its_part(skinning_rule rule, int part) {
    return part == normals &&
           (rule.way != 0 || rule.weighing == divided_again || rule.place >= shared_places);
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
        if (p.way == point && n.way == normal && placed_right && weighed_right) return point_ways[point]();
    if (p.way == 0 && n.way == 0 && p.weighing == n.weighing && p.weighing != 0 && p.place == 0 &&
        n.place == 0)
        return weighings[p.weighing].name();
    if (p.way == 0 && n.way == 0 && p.weighing == 0 && n.weighing == 0 && p.place == n.place &&
        (p.place == 1 || p.place == 3))
        return point_model_places[p.place].second();
    // Moved before the bones, `model` turns the normals the same way whether or not it comes again.
    if (p.way == 0 && n.way == 0 && p.weighing == 0 && n.weighing == 0 && p.place == 2 && n.place != 1)
        return point_model_places[2].second();
    return {};
}

// What the diagnosis says is right, after what is wrong: "the normals are right".
std::string right_outputs(const bool (&right)[outputs], bool together) {
    if (together)
        return right[normals] ? tr("the normals are right")
               : right[world] ? tr("the positions are right")
                              : "";
    if (right[drawn])
        return right[normals] ? tr("gl_Position and the normals are right") : tr("gl_Position is right");
    if (right[world])
        return right[normals] ? tr("the position output and the normals are right")
                              : tr("the position output is right");
    return right[normals] ? tr("the normals are right") : "";
}

// The vertices stage 3 grades: every vertex in the hidden checks; in the public ones every
// `public_vertex_step`-th, and the first vertex of each pair of bones those miss, so that the golden
// data stays small (grader/golden/GOLDEN_FORMAT.md, "Size") and still holds every pair of bones.
constexpr std::size_t public_vertex_step = 8;

std::vector<std::uint32_t> graded_vertices(const std::vector<vertex>& vertices, bool every_vertex) {
    std::vector<std::uint32_t> graded;
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < vertices.size(); ++i)
        if (i % public_vertex_step == 0) pairs.insert({vertices[i].bone_id[0], vertices[i].bone_id[1]});
    for (std::size_t i = 0; i < vertices.size(); ++i)
        if (every_vertex || i % public_vertex_step == 0 ||
            pairs.insert({vertices[i].bone_id[0], vertices[i].bone_id[1]}).second)
            graded.push_back(static_cast<std::uint32_t>(i));
    return graded;
}

// The graded vertices a skinning rule is tried on (their places among those graded): vertices
// between two bones, each with a weight of a tenth or more, so that every weighing shows; spread
// over as many pairs of bones as there are, in turn. A rule that fits them at every set of
// transforms names the mistake (a shader makes one mistake the same way at every vertex).
constexpr std::size_t searched_vertex_count = 64;

std::vector<std::size_t> searched_places(const std::vector<vertex>& vertices,
                                         const std::vector<std::uint32_t>& graded) {
    std::vector<std::pair<std::pair<int, int>, std::vector<std::size_t>>> by_pair; // in order of first use
    for (std::size_t i = 0; i < graded.size(); ++i) {
        const vertex& v = vertices[graded[i]];
        if (v.bone_id[0] == v.bone_id[1] || std::min(v.bone_weight[0], v.bone_weight[1]) < 26) continue;
        const std::pair<int, int> pair{v.bone_id[0], v.bone_id[1]};
        auto at =
            std::find_if(by_pair.begin(), by_pair.end(), [&](const auto& p) { return p.first == pair; });
        if (at == by_pair.end()) at = by_pair.insert(by_pair.end(), {pair, {}});
        at->second.push_back(i);
    }
    std::vector<std::size_t> places;
    if (by_pair.size() >= searched_vertex_count) {
        for (std::size_t k = 0; k < searched_vertex_count; ++k)
            places.push_back(by_pair[k * by_pair.size() / searched_vertex_count].second.front());
        return places;
    }
    for (std::size_t round = 0; places.size() < searched_vertex_count; ++round) {
        const std::size_t before = places.size();
        for (const auto& [pair, at] : by_pair)
            if (round < at.size() && places.size() < searched_vertex_count) places.push_back(at[round]);
        if (places.size() == before) break;
    }
    for (std::size_t i = 0; places.empty() && i < std::min(graded.size(), searched_vertex_count); ++i)
        places.push_back(i); // a rig without vertices between two bones: any
    return places;
}

// The mistake models' moves of the searched vertices (skinning_ways), asked whatever the student's
// shader did, so that the reference's grading records them for the student kit.
std::vector<search_vertex> bone_moves_of(const grading_context& context, const test_matrices& matrices,
                                         const std::vector<std::vector<bone_pose>>& globals,
                                         const std::vector<std::uint32_t>& graded) {
    const std::vector<vertex>& vertices = context.human.skin.vertices;
    const std::vector<std::size_t> places = searched_places(vertices, graded);
    const std::vector<std::size_t>& slots = normal_weighings();
    fw::byte_writer request;
    put_test_matrices(request, matrices);
    request.u32(static_cast<std::uint32_t>(globals.size()));
    for (const auto& g : globals) put_bone_poses(request, g);
    request.u32(static_cast<std::uint32_t>(places.size()));
    for (const std::size_t at : places) {
        request.u32(graded[at]);
        request.u32(static_cast<std::uint32_t>(slots.size()));
        for (const std::size_t k : slots) {
            const glm::vec2 w = weighings[k].weights(given_weights(vertices[graded[at]]));
            request.f32(w.x), request.f32(w.y);
        }
    }
    const task_reply reply = context.reference.run(skinning_ways, request.data());
    if (!reply.ok) throw grader_error(tr("the grader's mistake models failed: {0}", {reply.problem}));
    wire_reader in(reply.payload);
    if (in.u32() != globals.size() || in.u32() != places.size())
        throw wire_error("wrong counts in the mistake models' reply");
    std::vector<search_vertex> searched;
    for (const std::size_t at : places) searched.push_back({at, std::vector<bone_moves>(globals.size())});
    for (std::size_t f = 0; f < globals.size(); ++f)
        for (search_vertex& s : searched) {
            bone_moves& moves = s.sets[f];
            for (int first = 0; first < 2; ++first) {
                for (auto& way : moves.point[first])
                    for (glm::vec3& by : way) by = in.vec3();
                for (auto& way : moves.normal[first])
                    for (glm::vec3& by : way) by = in.vec3();
                moves.blended[first].resize(slots.size() * blended_normal_way_count);
                for (glm::vec3& n : moves.blended[first]) n = in.vec3();
            }
        }
    in.expect_end();
    return searched;
}

} // namespace

check_result check_stage3(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals) {
    check_result result = start_check(context, "stage3", tr("Stage 3. Skinning in the shader"));
    const test_matrices matrices = test_camera();
    const std::vector<vertex>& vertices = context.human.skin.vertices;
    const std::vector<std::uint32_t> graded = graded_vertices(vertices, context.config.hidden_inputs);
    const std::string request = skinning_request(matrices, graded, reference_globals);

    const task_reply expected_reply = context.reference.run(task::skinning, request);
    if (!expected_reply.ok)
        throw grader_error(tr("the reference failed stage 3: {0}", {expected_reply.problem}));
    const std::vector<frame> expected =
        read_frames(expected_reply.payload, reference_globals.size(), graded.size()).frames;
    const std::vector<search_vertex> searched = bone_moves_of(context, matrices, reference_globals, graded);
    const search_inputs search{vertices, graded, searched, reference_globals, matrices};

    const std::optional<captured> student = capture_student_shader(
        context.student_shader, request, reference_globals.size(), graded.size(), result);
    if (!student) return result;
    const std::vector<frame>& got = student->frames;
    const bool drawn_written = student->drawn;

    const float tol[2] = {context.config.tolerance.vertex_position, context.config.tolerance.vertex_normal};
    // The first wrong vertex and its frame, for each output.
    std::pair<int, std::size_t> wrong[outputs] = {{-1, 0}, {-1, 0}, {-1, 0}};
    bool right[outputs];
    for (int part = 0; part < outputs; ++part) {
        for (std::size_t k = 0; k < expected.size() && wrong[part].first < 0; ++k)
            wrong[part] = {first_wrong(expected[k], got[k], part, tolerance_of(tol, part)), k};
        right[part] = wrong[part].first < 0;
    }
    if (!drawn_written) right[drawn] = false, wrong[drawn] = {-1, 0}; // no values to show
    if (right[drawn] && right[world] && right[normals]) return passed(result);

    // The skeleton's shader passes the rest pose through `model`.
    bool unskinned = drawn_written; // the skeleton draws the rest pose
    for (std::size_t j = 0; j < got.size() && unskinned; ++j)
        for (std::size_t i = 0; i < graded.size() && unskinned; ++i)
            for (int part = 0; part < outputs && unskinned; ++part)
                unskinned = glm::length(rest_pose_output(vertices[graded[i]], matrices, part) -
                                        output_of(got[j][i], part)) <= tolerance_of(tol, part);
    if (unskinned)
        return failed(result, verdict::not_implemented,
                      tr("not implemented yet: the vertices stay in the rest pose"), {});

    // gl_Position drawn from the world position is one answer with it: "positions". Otherwise each
    // is explained apart.
    const bool together =
        drawn_written && right[drawn] == right[world] && drawn_from_world(got, matrices, 2 * tol[0]);
    std::optional<skinning_rule> rule[outputs];
    for (int part : {drawn, world})
        if (!right[part] && !(together && part == drawn) && !(part == drawn && !drawn_written))
            rule[part] = rule_taken(search, got, part, 2 * tol[0]);
    if (!right[normals])
        rule[normals] = rule_taken(search, got, normals, 2 * tol[1], rule[drawn] ? rule[drawn] : rule[world]);

    std::string diagnosis;
    if (together && rule[world] && rule[normals]) diagnosis = shared_mistake(*rule[world], *rule[normals]);
    if (diagnosis.empty()) {
        const auto said = [&](int part) {
            if (rule[part]) return rule_text(*rule[part], part);
            if (part == drawn && !drawn_written)
                return tr(
                    "it is never written, so nothing is drawn: end main() with gl_Position = projection * "
                    "view * vec4(position, 1.0)");
            if (part == normals || together) return tr("they differ from the reference's");
            if (part == world && right[drawn])
                return tr(
                    "it differs from the reference's, though gl_Position is right: compute both from the "
                    "same skinned point");
            return tr("it differs from the reference's");
        };
        // A mistake in one output is named first; which outputs are right comes last.
        std::vector<std::string> parts;
        if (together && !right[world]) parts.push_back(tr("positions: {0}", {said(world)}));
        if (!together && !right[drawn])
            parts.push_back(tr("gl_Position (what is drawn): {0}", {said(drawn)}));
        if (!together && !right[world])
            parts.push_back(tr("the position output (world space, for the lighting): {0}", {said(world)}));
        if (!right[normals])
            parts.push_back(rule[normals] && names_its_part(*rule[normals], normals)
                                ? said(normals)
                                : tr("normals: {0}", {said(normals)}));
        if (const std::string rest = right_outputs(right, together); !rest.empty()) parts.push_back(rest);
        for (const std::string& part : parts)
            diagnosis = diagnosis.empty() ? part : tr("{0}; {1}", {diagnosis, part});
    }

    std::vector<std::string> details;
    for (int part = 0; part < outputs; ++part) {
        const auto [v, k] = wrong[part];
        if (v < 0 || (together && part == drawn)) continue; // drawn from the position: one answer
        const vertex& input = vertices[graded[v]];
        const std::string index = std::to_string(graded[v]), first = std::to_string(input.bone_id[0]),
                          second = std::to_string(input.bone_id[1]),
                          first_weight = std::to_string(input.bone_weight[0]),
                          second_weight = std::to_string(input.bone_weight[1]),
                          which = test_pose_name(context, k);
        const skinned &want = expected[k][v], &seen = got[k][v];
        if (part == drawn) {
            details.push_back(
                tr("first wrong gl_Position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(tr("gl_Position: {0}", {expected_got(want.clip, seen.clip)}));
        } else if (part == world) {
            details.push_back(
                tr("first wrong position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(tr("position: {0}", {expected_got(want.position, seen.position)}));
        } else {
            details.push_back(
                tr("first wrong normal: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
                   {index, first, second, first_weight, second_weight, which}));
            details.push_back(tr("normal: {0}", {expected_got(want.normal, seen.normal)}));
        }
    }
    details.push_back(tr("tolerance: {0} for positions and gl_Position, {1} for unit normals",
                         {number(tol[0]), number(tol[1])}));
    failed(result, verdict::fail, diagnosis, details);
    const int worst = wrong[drawn].first >= 0 ? drawn : !right[world] ? world : normals;
    if (!right[worst])
        result.worst = worst_vertices(context, graded, expected, got, worst, tolerance_of(tol, worst));
    result.points = 0;
    for (int part = 0; part < outputs; ++part)
        if (right[part]) result.points += result.max_points * share[part];
    return result;
}

} // namespace grader
