// Stage 4. Interpolation: choose_poses at many times (at any constant pose rate, as the slides'
// "somehow from the time" allows), then interpolate on single bones, each part of the transform
// (rotation, scale, translation) against the ways students get it wrong. Half the points each.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/mistake_models.hpp"
#include "checks/timing.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"
#include "stages.hpp" // the types only: the student's functions run in the child

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace grader {
namespace {

std::string describe(const pose_blend& b, int digits = 4) {
    return tr("current {0}, next {1}, t {2}",
              {std::to_string(b.current), std::to_string(b.next), number(b.t, digits)});
}

// Where one answer is wrong for the way the student's code is taken to work; empty when it is
// right. In the student's terms: the first wrong answer of a mistake no way below explains.
std::string choice_diagnosis(const pose_blend& want, const pose_blend& got, float time, double rate,
                             int pose_count, float tol) {
    const float t_tol = parameter_tolerance(rate, time, tol);
    if (got.current == want.current && got.next == want.next && std::abs(want.t - got.t) <= t_tol) return {};
    if (got.current >= pose_count || got.next >= pose_count || got.current < 0 || got.next < 0)
        return tr("no wrap-around after the last pose: at time {0} the poses must be taken modulo the pose "
                  "count ({1})",
                  {number(time), std::to_string(pose_count)});
    if (got.t < -t_tol || got.t > 1.f + t_tol)
        return tr("t leaves [0, 1): it must be the fraction of the time, t = time - floor(time)");
    return tr("the pose or parameter chosen differs from floor(time) and its fraction");
}

// One way of choosing the poses at a constant rate, right or wrong: what it gives at `time`, where
// `got` says on which side of a whole number within float noise the student's answer fell.
struct choice_way {
    std::string name; // in the report's language; empty for the right way
    std::function<pose_blend(double rate, float time, const pose_blend& got)> expect;
};

// Made afresh for each count (the names hold it), in the report's language of the moment. A way
// whose answers differ from the right way's only in what it names: the first that explains every
// answer is the mistake, at whatever rate the student chose.
std::vector<choice_way> choice_ways(int n, float tol, float first_wrong_time) {
    const auto right = [n, tol](double k, float time, const pose_blend& got) {
        return expected_blend(k, time, n, got, tol);
    };
    // The side of a whole number is taken from got's fraction: its t may be more than one.
    const auto with = [right](auto change) {
        return [right, change](double k, float time, const pose_blend& got) {
            pose_blend e = right(k, time, {got.current, got.next, got.t - std::floor(got.t)});
            change(e, k * static_cast<double>(time), got);
            return e;
        };
    };
    return {
        {"", right},
        {tr("the next pose is not wrapped around: after the last pose ({0}) comes pose 0, "
            "next = (current + 1) % {1}",
            {std::to_string(n - 1), std::to_string(n)}),
         with([n](pose_blend& e, double, const pose_blend& got) {
             if (e.current == n - 1 && got.next == n) e.next = n;
         })},
        {tr("no wrap-around after the last pose: at time {0} the poses must be taken modulo the pose "
            "count ({1})",
            {number(first_wrong_time), std::to_string(n)}),
         [n, tol](double k, float time, const pose_blend& got) {
             pose_blend e = expected_blend(k, time, 1 << 30, got, tol);
             if (got.next == (e.current + 1) % n) e.next = got.next;
             return e;
         }},
        {tr("the parameter is reversed: t should grow from 0 at the current pose to 1 at the next"),
         [right](double k, float time, const pose_blend& got) {
             pose_blend e = right(k, time, {got.current, got.next, 1.f - got.t});
             e.t = 1.f - e.t;
             return e;
         }},
        {tr("the next pose is wrong: next = (current + 1), wrapping to 0 after the last pose"),
         with([](pose_blend& e, double, const pose_blend& got) { e.next = got.next; })},
        {tr("always pose 0: compute the current pose from the time, e.g. floor(time)"),
         [](double, float, const pose_blend& got) {
             return pose_blend{0, 0, got.t};
         }},
        {tr("t is the time itself, not its fraction: t = time - floor(time) lies in [0, 1)"),
         with([](pose_blend& e, double u, const pose_blend&) { e.t = static_cast<float>(u); })},
        {tr("t is taken from the wrapped pose number: t = time - floor(time), the fraction of the time "
            "itself, not time - current"),
         with([](pose_blend& e, double u, const pose_blend&) { e.t = static_cast<float>(u - e.current); })},
        {tr("the time is rounded to the nearest pose: the current pose is floor(time), the one we come "
            "from"),
         [n, tol](double k, float time, const pose_blend& got) {
             // t either from the rounded time (then in [-0.5, 0.5)) or the fraction as it should be.
             // Within float noise of a half, the student's float may have rounded either way.
             const double u = k * static_cast<double>(time);
             const double near = parameter_tolerance(k, time, tol);
             const double down = std::floor(u), up = down + 1;
             const double whole = std::abs(u - down - 0.5) > near                        ? std::round(u)
                                  : std::fmod(up, static_cast<double>(n)) == got.current ? up
                                                                                         : down;
             pose_blend e;
             e.current = static_cast<int>(std::fmod(whole, static_cast<double>(n)));
             e.next = (e.current + 1) % n;
             e.t = static_cast<float>(u - whole);
             if (std::abs(got.t - e.t) > near) e.t = static_cast<float>(u - std::floor(u));
             return e;
         }},
        // Last: the poses are right, t is none of the above.
        {tr("t does not go with the current pose: t must be the fraction of the same scaled time that "
            "gives the pose, t = x - floor(x) where current = floor(x) mod the pose count"),
         with([](pose_blend& e, double, const pose_blend& got) {
             if (got.t >= 0.f && got.t <= 1.f) e.t = got.t;
         })},
    };
}

// The pose count written into the code: the answers wrap around after `m`, not the argument.
// The next pose may wrap after either.
pose_blend hard_coded_blend(double k, float time, int n, int m, const pose_blend& got, float tol) {
    pose_blend e = expected_blend(k, time, m, got, tol);
    if (got.next == (e.current + 1) % n) e.next = got.next;
    return e;
}

bool same_blend(const pose_blend& want, const pose_blend& got, double rate, float time, float tol) {
    return got.current == want.current && got.next == want.next &&
           std::abs(got.t - want.t) <= parameter_tolerance(rate, time, tol);
}

struct interpolation_case {
    bone_pose a, b;
    float t;
};

glm::quat turn(float degrees, glm::vec3 axis) {
    return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// Pairs that tell slerp from lerp and nlerp (120 degrees apart), the short way from the long one
// (a negative dot product), plus every bone of each consecutive pair of the model's poses.
std::vector<interpolation_case> interpolation_cases(const grading_context& context) {
    const model& m = context.human;
    std::vector<interpolation_case> cases{
        {{turn(0, {0, 0, 1}), 1.f, {0, 0, 0}}, {turn(120, {0, 0, 1}), 2.f, {1, 2, 3}}, 0.25f},
        {{turn(10, {1, 1, 0}), 0.8f, {0, 1, 0}}, {turn(130, {1, 1, 0}), 1.2f, {0, 0, 1}}, 0.6f},
        {{turn(170, {0, 1, 0}), 1.f, {0, 0, 0}}, {-turn(200, {0, 1, 0}), 1.f, {0, 0, 0}}, 0.5f},
        {{turn(20, {1, 0, 0}), 1.f, {0, 0, 0}}, {-turn(100, {1, 0, 0}), 1.f, {0, 0, 0}}, 0.3f},
    };
    for (std::size_t k = 0; k < m.poses.size(); ++k)
        for (std::size_t i = 0; i < m.bones.size(); ++i)
            cases.push_back({m.poses[k][i], m.poses[(k + 1) % m.poses.size()][i], 0.35f});
    // The hidden checks: pairs of random transforms at parameters the student kit never asked.
    if (context.config.hidden_inputs) {
        const std::vector<bone_pose> random = random_transforms(context.config.seed, 2 * max_bones);
        for (int i = 0; i < max_bones; ++i)
            cases.push_back(
                {random[2 * i], random[2 * i + 1], 0.05f + 0.9f * static_cast<float>(i) / max_bones});
    }
    return cases;
}

// The ways of blending each part that the mistake models try (blend_ways in
// checks/mistake_models.hpp), by what the report says of each, in the report's language of the
// moment; empty for the right way, the first.
std::vector<std::string> rotation_ways() {
    return {
        "",
        tr("lerped without normalising: use glm::slerp (a lerped quaternion is not a rotation)"),
        tr("lerped and normalised (nlerp): close, but not constant speed; use glm::slerp"),
        tr("lerped and normalised (nlerp), without the shortest path either; use glm::slerp"),
        tr("the shortest path is not taken: when dot(a, b) < 0, negate one quaternion before slerping "
           "(glm::slerp does)"),
        tr("reversed: slerp(b, a, t) goes from the second to the first"),
        tr("not interpolated: always the first rotation"),
        tr("not interpolated: always the second rotation"),
    };
}

// Scale and translation are mixed the same way, and go wrong the same ways.
std::vector<std::string> mix_ways() {
    return {
        "",
        tr("reversed: mix(b, a, t) goes from the second to the first"),
        tr("not interpolated: always the first"),
        tr("not interpolated: always the second"),
        tr("a + t * b instead of mix(a, b, t) = a + t * (b - a)"),
        tr("a * (1 - t) + b instead of mix(a, b, t) = a * (1 - t) + b * t"),
        tr("the midpoint (a + b) / 2 whatever t"),
    };
}

// What each way gives for each case, by way then case.
struct blend_table {
    std::vector<std::vector<glm::quat>> rotation;
    std::vector<std::vector<float>> scale;
    std::vector<std::vector<glm::vec3>> translation;
    known_easings easings; // at the cases' parameters: a weight may be one of them
};

blend_table ask_blends(const grading_context& context, const std::string& interpolate_request,
                       std::size_t cases) {
    const task_reply reply = context.reference.run(blend_ways, interpolate_request);
    if (!reply.ok) throw grader_error(tr("the grader's mistake models failed: {0}", {reply.problem}));
    wire_reader in(reply.payload);
    if (in.u32() != cases) throw wire_error("wrong count in the mistake models' reply");
    blend_table table;
    table.rotation.assign(rotation_blend_count, std::vector<glm::quat>(cases));
    table.scale.assign(mix_blend_count, std::vector<float>(cases));
    table.translation.assign(mix_blend_count, std::vector<glm::vec3>(cases));
    for (auto& way : table.rotation)
        for (glm::quat& q : way) q = in.quat_wxyz();
    for (auto& way : table.scale)
        for (float& x : way) x = in.f32();
    for (auto& way : table.translation)
        for (glm::vec3& v : way) v = in.vec3();
    in.expect_end();
    return table;
}

std::vector<float> parameters_of(const std::vector<interpolation_case>& cases) {
    std::vector<float> parameters;
    for (const interpolation_case& c : cases)
        if (std::find(parameters.begin(), parameters.end(), c.t) == parameters.end())
            parameters.push_back(c.t);
    return parameters;
}

bool close(const glm::quat& x, const glm::quat& y, float tol) { // the same rotation up to sign
    const auto near = [tol](const glm::quat& p, const glm::quat& q) {
        return std::abs(p.w - q.w) <= tol && std::abs(p.x - q.x) <= tol && std::abs(p.y - q.y) <= tol &&
               std::abs(p.z - q.z) <= tol;
    };
    return near(x, y) || near(x, -y);
}
bool close(float x, float y, float tol) {
    return std::abs(x - y) <= tol;
}
bool close(const glm::vec3& x, const glm::vec3& y, float tol) {
    return glm::length(x - y) <= tol;
}

// The first way whose outputs (by way, then case) are what the student's interpolate gave for one
// part of the transform in every case: its index, or -1.
template <class T, class Part>
int way_taken(const std::vector<std::vector<T>>& outputs, const std::vector<bone_pose>& got, Part part,
              float tol) {
    for (std::size_t w = 0; w < outputs.size(); ++w) {
        bool fits = true;
        for (std::size_t i = 0; i < got.size() && fits; ++i) fits = close(outputs[w][i], part(got[i]), tol);
        if (fits) return static_cast<int>(w);
    }
    return -1;
}

// Where `got` lies against the way from a to b: how far along it (0 at a, 1 at b, below 0 when
// turned away from b), how far off it, and the way's length, in the part's own units (for a
// rotation, on the sphere of unit quaternions: half the angle turned).
struct place_on_way {
    float along = 0, off = 0, length = 0;
};

place_on_way place_on(float a, float b, float got) {
    const float length = std::abs(b - a);
    return {length > 0 ? (got - a) / (b - a) : 0.f, length > 0 ? 0.f : std::abs(got - a), length};
}
place_on_way place_on(const glm::vec3& a, const glm::vec3& b, const glm::vec3& got) {
    const glm::vec3 d = b - a;
    const float length = glm::length(d);
    if (length == 0) return {0, glm::length(got - a), 0};
    const float along = glm::dot(got - a, d) / (length * length);
    return {along, glm::length(got - a - along * d), length};
}
place_on_way place_on(const glm::quat& a, const glm::quat& b, const glm::quat& got) {
    // On the great circle through a and b, the shorter way (q and -q are one rotation): in the plane
    // of a and the part of b at right angles to it.
    const glm::vec4 p(a.w, a.x, a.y, a.z);
    glm::vec4 q(b.w, b.x, b.y, b.z), g(got.w, got.x, got.y, got.z);
    if (glm::dot(p, q) < 0) q = -q;
    if (glm::dot(p, g) < 0) g = -g;
    const glm::vec4 across = q - glm::dot(p, q) * p;
    const float across_length = glm::length(across);
    if (across_length < 1e-6f) return {0, glm::length(g - p), 0};
    const glm::vec4 e = across / across_length;
    const float x = glm::dot(g, p), y = glm::dot(g, e), length = std::atan2(across_length, glm::dot(p, q));
    return {std::atan2(y, x) / length, glm::length(g - x * p - y * e), length};
}

// The weight w with which `got` lies on the way from a to b, and how precisely the pair tells it;
// nothing when a and b are too close to tell any weight.
struct weight {
    float w = 0, precision = 0;
};
constexpr float least_separation = 0.05f;

template <class T> std::optional<weight> weight_on(const T& a, const T& b, const T& got, float tol) {
    const place_on_way at = place_on(a, b, got);
    // For a rotation, the separation is the angle turned: twice the way on the sphere.
    const float separation = std::is_same_v<T, glm::quat> ? 2 * at.length : at.length;
    if (separation < least_separation) return std::nullopt;
    return weight{at.along, tol / separation};
}

// Whether `got` lies at weight w on the way from a to b, within `tol` (for a rotation, whose parts
// close() takes within tol each, within 2 tol of that point).
template <class T> bool lies_at(const T& a, const T& b, const T& got, float w, float tol) {
    const place_on_way at = place_on(a, b, got);
    return std::hypot(at.off, (at.along - w) * at.length) <= (std::is_same_v<T, glm::quat> ? 2 * tol : tol);
}

// The weight a part was blended with at each parameter t. `confirmed` when it is plainly one
// function of t: for a rotation or a translation, lying on the way from a to b says so; a scale
// always lies on it, so there two pairs at one t must agree.
struct weight_function {
    std::vector<std::pair<float, float>> at; // (t, w), by t
    bool confirmed = false;
};

// The weight each parameter t was blended with, when every case fits one weight per t and that is
// not t itself: the part is blended right, but at w(t) instead of t.
template <class T, class Part>
std::optional<weight_function> weights_taken(const std::vector<interpolation_case>& cases,
                                             const std::vector<bone_pose>& got, Part part, float tol) {
    struct at_t {
        float t;
        weight w;
        int pairs; // how many pairs tell a weight at t
    };
    std::vector<at_t> best; // the most precise weight seen at each t
    const auto find_t = [&](float t) {
        return std::find_if(best.begin(), best.end(), [t](const at_t& b) { return b.t == t; });
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::optional<weight> w = weight_on<T>(part(cases[i].a), part(cases[i].b), part(got[i]), tol);
        if (!w) continue;
        const auto at = find_t(cases[i].t);
        if (at == best.end()) {
            best.push_back({cases[i].t, *w, 1});
            continue;
        }
        ++at->pairs;
        if (w->precision < at->w.precision) at->w = *w;
    }
    if (best.empty()) return std::nullopt;
    bool other_than_t = false;
    weight_function result;
    result.confirmed = !std::is_same_v<T, float>;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto at = find_t(cases[i].t);
        if (at == best.end()) {
            // No pair tells this t: the part must stay near a, as any weight keeps it there.
            if (!close(part(cases[i].a), part(got[i]), tol + 2 * least_separation)) return std::nullopt;
            continue;
        }
        if (!lies_at(part(cases[i].a), part(cases[i].b), part(got[i]), at->w.w, tol)) return std::nullopt;
        other_than_t |= std::abs(at->w.w - cases[i].t) > at->w.precision;
    }
    if (!other_than_t) return std::nullopt;
    for (const at_t& b : best) {
        result.at.push_back({b.t, b.w.w});
        result.confirmed |= b.pairs >= 2;
    }
    std::sort(result.at.begin(), result.at.end());
    return result;
}

// A weight function by name, when it is a common one: "1 - t", "t^2", a known easing, or the
// student's own ease; else its values at a few parameters.
// Empty when it is none of these and not confirmed.
std::string describe_weights(const weight_function& weights, const std::vector<float>& own_ease,
                             const known_easings& easings, float tol) {
    std::vector<float> ts, ws;
    for (const auto& [t, w] : weights.at) ts.push_back(t), ws.push_back(w);
    const std::vector<std::pair<const char*, std::function<float(float)>>> forms{
        {"1 - t", [](float t) { return 1 - t; }}, {"t / 2", [](float t) { return t / 2; }},
        {"2t", [](float t) { return 2 * t; }},    {"sqrt(t)", [](float t) { return std::sqrt(t); }},
        {"t^2", [](float t) { return t * t; }},   {"t^3", [](float t) { return t * t * t; }},
    };
    for (const auto& [name, f] : forms) {
        bool same = true;
        for (std::size_t i = 0; i < ts.size(); ++i) same = same && std::abs(ws[i] - f(ts[i])) <= tol;
        if (same) return name;
    }
    if (!own_ease.empty()) {
        bool same = true;
        for (std::size_t i = 0; i < ts.size(); ++i) same = same && std::abs(ws[i] - own_ease[i]) <= tol;
        if (same) return "ease(t)";
    }
    const std::string known = known_easing_of(easings, ts, ws, tol);
    if (!known.empty()) return known;
    if (!weights.confirmed) return {};
    std::string text;
    for (std::size_t i = 0; i < ts.size() && i < 4; ++i)
        text += (text.empty() ? "" : ", ") + ("w(" + number(ts[i]) + ") = " + number(ws[i]));
    return text;
}

// What is wrong with interpolate, part by part; empty when each part is blended the right way.
// `own_ease` gives the student's ease at the cases' distinct parameters, when asked.
std::string
interpolation_diagnosis(const std::vector<interpolation_case>& cases, const blend_table& blends,
                        const std::vector<bone_pose>& got, float tol,
                        const std::function<std::vector<float>(const std::vector<float>&)>& own_ease) {
    const std::vector<std::string> rotation = rotation_ways(), mix = mix_ways();
    const auto rotation_of = [](const bone_pose& p) { return p.rotation; };
    const auto scale_of = [](const bone_pose& p) { return p.scale; };
    const auto translation_of = [](const bone_pose& p) { return p.translation; };
    const int r = way_taken(blends.rotation, got, rotation_of, tol);
    const int s = way_taken(blends.scale, got, scale_of, tol);
    const int t = way_taken(blends.translation, got, translation_of, tol);
    // The same wrong blend of all three parts is one mistake with a name of its own.
    if (r == 5 && s == 1 && t == 1)
        return tr("the parameter is reversed: t = 0 must give the first transform, t = 1 the second");
    if (r == 6 && s == 2 && t == 2)
        return tr(
            "always one pose: interpolate returns its first transform; blend the two with slerp and mix");
    if (r == 7 && s == 3 && t == 3)
        return tr(
            "always one pose: interpolate returns its second transform; blend the two with slerp and mix");
    // A part no way explains may be blended the right way at another weight than t.
    using weights = std::optional<weight_function>;
    const weights rw = r < 0 ? weights_taken<glm::quat>(cases, got, rotation_of, tol) : std::nullopt;
    const weights sw = s < 0 ? weights_taken<float>(cases, got, scale_of, tol) : std::nullopt;
    const weights tw = t < 0 ? weights_taken<glm::vec3>(cases, got, translation_of, tol) : std::nullopt;
    // The student's own ease at the parameters, asked once, to tell t eased twice.
    std::vector<float> parameters;
    for (const weights& w : {rw, sw, tw})
        if (w)
            for (const auto& [p, _] : w->at)
                if (std::find(parameters.begin(), parameters.end(), p) == parameters.end())
                    parameters.push_back(p);
    const std::vector<float> eased = parameters.empty() ? std::vector<float>{} : own_ease(parameters);
    const auto named = [&](const weight_function& w) {
        std::vector<float> own;
        for (const auto& [p, _] : w.at)
            if (eased.size() == parameters.size())
                own.push_back(eased[static_cast<std::size_t>(
                    std::find(parameters.begin(), parameters.end(), p) - parameters.begin())]);
        return describe_weights(w, own, blends.easings, tol);
    };
    // One weight function for the three parts, where each tells it.
    const auto same_weights = [&](const weight_function& a, const weight_function& b) {
        for (const auto& [t, w] : a.at)
            for (const auto& [u, v] : b.at)
                if (t == u && std::abs(w - v) > tol) return false;
        return true;
    };
    // All three at one weight: interpolate changes its parameter before blending, most often by
    // easing it, which the caller has already done (stage 5).
    if (rw && sw && tw && same_weights(*rw, *sw) && same_weights(*rw, *tw)) {
        const std::string w = named(*rw);
        if (w == "ease(t)")
            return tr("t is eased inside interpolate as well: the caller already eases it (stage 5), so the "
                      "poses are eased twice; interpolate must blend at t as given");
        if (!w.empty())
            return tr("interpolate blends at {0} instead of t: the caller already eases t (stage 5); blend "
                      "at t as given",
                      {w});
    }
    // A part's mistake: a way's name, else the weight it was blended with; empty for none known.
    const auto mistake = [&](int way, const std::string& way_name, const weights& w) {
        if (way > 0) return way_name;
        const std::string name = w ? named(*w) : std::string();
        return name.empty() ? name : tr("blended with the weight {0} instead of t", {name});
    };
    const std::string rm = mistake(r, r > 0 ? rotation[r] : "", rw);
    const std::string sm = mistake(s, s > 0 ? mix[s] : "", sw);
    const std::string tm = mistake(t, t > 0 ? mix[t] : "", tw);
    if (r < 0 && s < 0 && t < 0 && rm.empty() && sm.empty() && tm.empty())
        return tr("interpolate differs from the reference's");
    std::vector<std::string> parts;
    if (r != 0)
        parts.push_back(rm.empty() ? tr("rotation differs from the reference's") : tr("rotation: {0}", {rm}));
    if (s != 0)
        parts.push_back(sm.empty() ? tr("scale differs from the reference's") : tr("scale: {0}", {sm}));
    if (t != 0)
        parts.push_back(tm.empty() ? tr("translation differs from the reference's")
                                   : tr("translation: {0}", {tm}));
    std::string text;
    for (const std::string& p : parts) text += (text.empty() ? "" : "; ") + p;
    return text.empty() ? text : "interpolate: " + text;
}

check_result& fraction_of(check_result& r, double fraction) {
    r.points = r.max_points * fraction;
    return r;
}

// The first answer that the right way at `rate` does not give, or the answers' count.
std::size_t first_wrong(const rate_answers& a, double rate, float tol) {
    for (std::size_t i = 0; i < a.times.size(); ++i)
        if (!same_blend(expected_blend(rate, a.times[i], a.pose_count, a.blends[i], tol), a.blends[i], rate,
                        a.times[i], tol))
            return i;
    return a.times.size();
}

// Why the answers for one pose count are wrong, named at the rate the student chose (any
// constant rate is right: "somehow from the time"); empty when they are right. `rate` is the rate
// they were compared at, `constant` whether the student's was found.
std::string answers_problem(const rate_answers& a, float tol, double& rate, bool& constant) {
    const int n = a.pose_count;
    std::vector<rate_candidate> candidates = candidate_rates(a.times, a.blends, n, tol);
    constant = !candidates.empty();
    candidates.push_back({1, n}); // the slides' example, when no rate fits
    const auto fits = [&](double k, auto expect) {
        for (std::size_t i = 0; i < a.times.size(); ++i)
            if (!same_blend(expect(k, a.times[i], a.blends[i]), a.blends[i], k, a.times[i], tol))
                return false;
        return true;
    };
    // A valid rate, when one is seen, is named with any mistake: the student need not change it.
    const auto at_rate = [](const std::string& problem, double k) {
        return k == 1 ? problem
                      : tr("{0}; the pose rate ({1}) is a valid choice", {problem, describe_rate(k)});
    };
    for (const rate_candidate& c : candidates) {
        rate = c.rate;
        const std::size_t wrong = first_wrong(a, c.rate, tol);
        if (wrong == a.times.size()) return {};
        if (c.wraps_at != 0 && c.wraps_at != n) {
            const auto hard_coded = [&](double k, float time, const pose_blend& got) {
                return hard_coded_blend(k, time, n, c.wraps_at, got, tol);
            };
            if (fits(c.rate, hard_coded))
                return at_rate(tr("the pose count is hard-coded: the poses wrap around after {0}, but there "
                                  "are {1}; use the argument pose_count",
                                  {std::to_string(c.wraps_at), std::to_string(n)}),
                               c.rate);
            continue;
        }
        for (const choice_way& w : choice_ways(n, tol, a.times[wrong]))
            if (!w.name.empty() && fits(c.rate, w.expect)) return at_rate(w.name, c.rate);
    }
    // No way explains every answer: the first wrong one, at the rate found, else at floor(time).
    rate = constant ? candidates.front().rate : 1.0;
    const std::size_t i = first_wrong(a, rate, tol);
    return choice_diagnosis(expected_blend(rate, a.times[i], n, a.blends[i], tol), a.blends[i], a.times[i],
                            rate, n, tol);
}

// The choose_poses half: empty when every answer fits one constant rate; else the diagnosis,
// with the first wrong answer in `details`.
std::string choice_problem(const grading_context& context, const rate_answers& main,
                           const rate_answers& other, std::vector<std::string>& details,
                           std::vector<std::string>& notes) {
    const float tol = context.config.tolerance.parameter;
    for (const rate_answers* a : {&main, &other}) {
        // Each count on its own: "all the poses once every 10 s" is a constant rate for any one
        // model, and another one for each count.
        double k = 1;
        bool constant = false;
        const std::string problem = answers_problem(*a, tol, k, constant);
        if (problem.empty()) continue;
        const std::size_t i = std::min(first_wrong(*a, k, tol), a->times.size() - 1);
        const pose_blend want = expected_blend(k, a->times[i], a->pose_count, a->blends[i], tol);
        const std::string rate =
            constant ? describe_rate(k) : tr("no constant pose rate fits: compared with floor(time)");
        details = {tr("choose_poses, first wrong at time {0} ({1} poses; {2})",
                      {number(a->times[i]), std::to_string(a->pose_count), rate}),
                   expected_got(want, a->blends[i],
                                [](const pose_blend& b, int digits) { return describe(b, digits); })};
        return problem;
    }
    const double k = find_pose_rate(main.times, main.blends, main.pose_count, tol).rate;
    const std::string argument = k == 1 ? std::string("time") : number(static_cast<float>(k), 6) + " * time";
    notes.push_back(
        tr("pose rate: {0} (current = floor({1}) mod the pose count)", {describe_rate(k), argument}));
    return {};
}

} // namespace

check_result check_stage4(const grading_context& context) {
    check_result result = start_check(context, "stage4", tr("Stage 4. Interpolation between the poses"));
    const int pose_count = static_cast<int>(context.human.poses.size());
    // A second count, never the model's: a count written into the code shows on one of the two.
    const rate_answers main = ask_rate(context, pose_count), other = ask_rate(context, pose_count + 3);

    const std::vector<interpolation_case> cases = interpolation_cases(context);
    fw::byte_writer interpolate_request;
    interpolate_request.u32(static_cast<std::uint32_t>(cases.size()));
    for (const auto& c : cases)
        put_bone_pose(interpolate_request, c.a), put_bone_pose(interpolate_request, c.b),
            interpolate_request.f32(c.t);
    const task_reply want_interp = context.reference.run(task::interpolate, interpolate_request.data());
    if (!want_interp.ok) throw grader_error(tr("the reference failed stage 4: {0}", {want_interp.problem}));
    wire_reader expected_in(want_interp.payload);
    std::vector<bone_pose> expected_poses;
    for (std::size_t i = 0; i < cases.size(); ++i) expected_poses.push_back(expected_in.pose());

    // Asked whatever the student did, so that grading the reference records the answers.
    blend_table blends = ask_blends(context, interpolate_request.data(), cases.size());
    blends.easings = ask_known_easings(context.reference, parameters_of(cases));
    const task_reply got_interp = context.student.run(task::interpolate, interpolate_request.data());
    for (const rate_answers* a : {&main, &other}) {
        if (!a->reply.ok) return errored(result, a->reply);
        if (!a->malformed.empty()) return errored(result, a->reply, a->malformed);
    }
    if (!got_interp.ok) return errored(result, got_interp);
    std::vector<bone_pose> poses;
    try {
        wire_reader in(got_interp.payload);
        for (std::size_t i = 0; i < cases.size(); ++i) poses.push_back(in.pose());
        in.expect_end();
    } catch (const wire_error& e) {
        return errored(result, got_interp, tr("sent a malformed reply: {0}", {e.what()}));
    }

    bool stub_choice = true, stub_interp = true;
    for (const rate_answers* a : {&main, &other})
        for (const pose_blend& b : a->blends) stub_choice &= b.current == 0 && b.next == 0 && b.t == 0.f;
    for (std::size_t i = 0; i < cases.size(); ++i)
        stub_interp &= matrix_difference(poses[i], cases[i].a) == 0.f;
    if (stub_choice && stub_interp)
        return failed(result, verdict::not_implemented, tr("not implemented yet"), {});

    std::vector<std::string> details;
    const std::string choose_problem = choice_problem(context, main, other, details, result.notes);

    const float interp_tol = context.config.tolerance.interpolated;
    std::string interp_problem;
    for (std::size_t i = 0; i < cases.size() && interp_problem.empty(); ++i) {
        if (matrix_difference(expected_poses[i], poses[i]) <= interp_tol) continue;
        // The student's own ease, to tell an interpolate that eases its parameter again.
        const auto own_ease = [&context](const std::vector<float>& parameters) {
            std::vector<float> values;
            const task_reply reply = context.student.run(task::ease, easing_request(parameters));
            if (!reply.ok) return values;
            try {
                wire_reader in(reply.payload);
                for (std::size_t k = 0; k < parameters.size(); ++k) values.push_back(in.f32());
                in.expect_end();
            } catch (const wire_error&) {
                values.clear();
            }
            return values;
        };
        interp_problem = interpolation_diagnosis(cases, blends, poses, 10 * interp_tol, own_ease);
        if (interp_problem.empty()) interp_problem = tr("interpolate differs from the reference's");
        details.push_back(tr("interpolate, first wrong: from {0} to {1} at t = {2}",
                             {describe(cases[i].a), describe(cases[i].b), number(cases[i].t)}));
        for (const std::string& line : describe_difference(expected_poses[i], poses[i], interp_tol))
            details.push_back(line);
    }
    if (choose_problem.empty() && interp_problem.empty()) return passed(result);
    const double earned = (choose_problem.empty() ? 0.5 : 0.0) + (interp_problem.empty() ? 0.5 : 0.0);
    const std::string diagnosis = choose_problem.empty() ? interp_problem
                                  : interp_problem.empty()
                                      ? choose_problem
                                      : tr("{0}; and {1}", {choose_problem, interp_problem});
    failed(result, verdict::fail, diagnosis, details);
    return fraction_of(result, earned);
}

} // namespace grader
