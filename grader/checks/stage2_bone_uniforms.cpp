// Stage 2. Bone uniforms: find_bone_uniforms and upload_bone_uniforms on the grader's own probe
// program, read back through the grader's own locations. The runner also says which names the
// student looked up and which glUniform calls OpenGL refused (runner/uniform_calls.hpp), and how
// long the student's own shader declares the three arrays: the slides ask for 64 elements each.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace grader {
namespace {

using table = std::array<int, max_bones>;

struct asked_name {
    std::string name;
    int location = -1;
    std::uint32_t times = 0;
};

struct refused_call {
    std::string function;
    int location = -1, count = 1;
    std::uint32_t error = 0;
};

struct uniform_reply {
    std::array<table, 3> student, truth; // rotation, translation, scale
    std::vector<bone_pose> values;       // read back after the student's upload
    std::vector<asked_name> names;       // what find_bone_uniforms looked up
    std::uint32_t refused_count = 0;
    std::vector<refused_call> refused; // the first glUniform calls OpenGL refused
    std::array<int, 3> declared{};     // the arrays' sizes in the student's shader; -1: it does not compile
};

uniform_reply read_reply(const std::string& payload) {
    wire_reader in(payload);
    uniform_reply r;
    for (auto* tables : {&r.student, &r.truth})
        for (table& t : *tables)
            for (int& location : t) location = in.i32();
    for (int i = 0; i < max_bones; ++i) r.values.push_back(in.pose());
    r.names.resize(in.u32());
    for (asked_name& n : r.names) n.name = in.text(1000), n.location = in.i32(), n.times = in.u32();
    r.refused_count = in.u32();
    r.refused.resize(in.u32());
    for (refused_call& c : r.refused)
        c.function = in.text(100), c.location = in.i32(), c.count = in.i32(), c.error = in.u32();
    for (int& size : r.declared) size = in.i32();
    in.expect_end();
    return r;
}

bool near(float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance;
}

bool same_rotation(const glm::quat& got, const glm::quat& sent, float tol) {
    return near(got.w, sent.w, tol) && near(got.x, sent.x, tol) && near(got.y, sent.y, tol) &&
           near(got.z, sent.z, tol);
}

// The rotation read back holds (x, y, z, w) in the (w, x, y, z) slots.
bool xyzw_order(const glm::quat& got, const glm::quat& sent, float tol) {
    return near(got.w, sent.x, tol) && near(got.x, sent.y, tol) && near(got.y, sent.z, tol) &&
           near(got.z, sent.w, tol);
}

// What the runner puts in every uniform before the student's upload (runner/bone_uniforms.hpp).
bool untouched(const glm::quat& q) {
    return q.w == -7.f && q.x == -7.f && q.y == -7.f && q.z == -7.f;
}
bool untouched(const glm::vec3& v) {
    return v == glm::vec3(-7.f);
}
bool untouched(float v) {
    return v == -7.f;
}

const char* array_names[3] = {"bone_rotation", "bone_translation", "bone_scale"};
const char* array_types[3] = {"vec4", "vec3", "float"};
const char* array_setters[3] = {"glUniform4f", "glUniform3f", "glUniform1f"};

// "bone_rotation, bone_translation and bone_scale": the arrays that `pick` holds for.
template <class Pick> std::vector<int> arrays_where(Pick pick) {
    std::vector<int> picked;
    for (int a = 0; a < 3; ++a)
        if (pick(a)) picked.push_back(a);
    return picked;
}
std::string array_list(const std::vector<int>& arrays) {
    std::string text;
    for (std::size_t k = 0; k + 1 < arrays.size(); ++k)
        text += (k == 0 ? "" : ", ") + std::string(array_names[arrays[k]]);
    const std::string last = arrays.empty() ? "" : array_names[arrays.back()];
    return text.empty() ? last : tr("{0} and {1}", {text, last});
}

// "0..60", "5", "3, 9..12": the indices of a set, as ranges.
std::string ranges(const std::vector<int>& indices) {
    std::string text;
    for (std::size_t i = 0; i < indices.size();) {
        std::size_t j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
        text += (text.empty() ? "" : ", ") + std::to_string(indices[i]) +
                (j > i ? ".." + std::to_string(indices[j]) : std::string());
        i = j + 1;
    }
    return text;
}

// "a; b": the parts of a diagnosis, each a sentence of its own.
void add(std::string& text, const std::string& said) {
    text += (text.empty() ? "" : "; ") + said;
}

// The state of one element (a location, or one part of one bone's value).
enum class element { right, missing, wrong };

struct upload_state {
    std::array<std::array<element, max_bones>, 3> location, value;
    std::size_t count(element e) const {
        std::size_t n = 0;
        for (const auto* table : {&location, &value})
            for (const auto& a : *table) n += static_cast<std::size_t>(std::count(a.begin(), a.end(), e));
        return n;
    }
};

std::vector<int> where(const std::array<element, max_bones>& a, element e) {
    std::vector<int> indices;
    for (int i = 0; i < max_bones; ++i)
        if (a[i] == e) indices.push_back(i);
    return indices;
}

// The edit distance of two short names, to tell which array a misspelt name was meant for.
std::size_t distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// Which array a name looked up was meant for: the one its letters start with, or the nearest (a
// misspelling); -1 for none near.
int array_of(const std::string& name) {
    const std::string stem = name.substr(0, name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"));
    int best = -1;
    std::size_t best_distance = 4; // "bone_rot" is not meant for bone_rotation
    for (int a = 0; a < 3; ++a)
        if (const std::size_t d = distance(stem, array_names[a]); d < best_distance)
            best = a, best_distance = d;
    return best;
}

bool digits(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// How a name for array `a` was written wrong, by what find_bone_uniforms looked up for it.
enum class naming { right, no_index, one_index_for_all, no_brackets, index_not_a_number, unknown };

struct name_mistake {
    naming kind = naming::right;
    std::string example; // a name as the student looked it up
};

name_mistake name_mistake_of(const uniform_reply& r, const upload_state& state, int a) {
    if (std::count(state.location[a].begin(), state.location[a].end(), element::right) == max_bones)
        return {};
    const std::string array = array_names[a];
    std::vector<const asked_name*> mine;
    for (const asked_name& n : r.names)
        if (array_of(n.name) == a) mine.push_back(&n);
    for (const asked_name* n : mine)
        if (n->name == array) return {naming::no_index, n->name};
    if (mine.size() == 1 && mine[0]->times > 1 && mine[0]->location >= 0)
        return {naming::one_index_for_all, mine[0]->name};
    for (const asked_name* n : mine) {
        if (n->location != -1) continue;
        const std::string rest = n->name.rfind(array, 0) == 0 ? n->name.substr(array.size()) : "";
        if (digits(rest)) return {naming::no_brackets, n->name};
        if (rest.size() > 2 && rest.front() == '[' && rest.back() == ']' &&
            !digits(rest.substr(1, rest.size() - 2)))
            return {naming::index_not_a_number, n->name};
        // Any other name the program lacks, but for an element past the 64th (looked up to see).
        const std::string index = rest.size() > 2 ? rest.substr(1, rest.size() - 2) : "";
        if (rest.empty() || rest.front() != '[' || rest.back() != ']' || !digits(index) ||
            std::stoul(index.substr(0, 6)) < max_bones)
            return {naming::unknown, n->name};
    }
    return {};
}

// The name mistakes of the three arrays, each said once for all the arrays it holds for.
std::string name_diagnosis(const std::array<name_mistake, 3>& mistakes) {
    std::string text;
    for (naming kind : {naming::no_index, naming::one_index_for_all, naming::no_brackets,
                        naming::index_not_a_number, naming::unknown}) {
        const std::vector<int> arrays = arrays_where([&](int a) { return mistakes[a].kind == kind; });
        if (arrays.empty()) continue;
        std::vector<std::string> quoted;
        for (int a : arrays) quoted.push_back("\"" + mistakes[a].example + "\"");
        std::string names = quoted[0];
        for (std::size_t k = 1; k + 1 < quoted.size(); ++k) names += ", " + quoted[k];
        if (quoted.size() > 1) names = tr("{0} and {1}", {names, quoted.back()});
        const std::string first = array_names[arrays[0]];
        switch (kind) {
        case naming::no_index:
            add(text,
                tr("looked up {0} without an index, which is the location of element 0 alone: element i "
                   "is named \"{1}[\" + std::to_string(i) + \"]\"",
                   {names, first}));
            break;
        case naming::one_index_for_all:
            add(text, tr("looked up {0} for every element: element i is named \"{1}[\" + std::to_string(i) + "
                         "\"]\"",
                         {names, first}));
            break;
        case naming::no_brackets:
            add(text, tr("looked up {0}: the brackets around the index are missing, as in \"{1}[0]\"",
                         {names, first}));
            break;
        case naming::index_not_a_number:
            add(text, tr("looked up {0}: the index goes into the name as a number, \"{1}[\" + "
                         "std::to_string(i) + \"]\"",
                         {names, first}));
            break;
        default: // each misspelling for its own array
            for (int a : arrays)
                add(text,
                    tr("no location for any {0}[i]: looked up \"{1}\", which the shader does not have; the "
                       "name must be exactly \"{0}[0]\", \"{0}[1]\", ...",
                       {array_names[a], mistakes[a].example}));
        }
    }
    return text;
}

// "bone_rotation[61..63], bone_translation[61..63] and bone_scale[61..63]".
std::string elements_list(const std::vector<int>& arrays, const std::vector<int>& indices) {
    std::vector<std::string> items;
    for (int a : arrays) items.push_back(std::string(array_names[a]) + "[" + ranges(indices) + "]");
    std::string text = items[0];
    for (std::size_t k = 1; k + 1 < items.size(); ++k) text += ", " + items[k];
    return items.size() > 1 ? tr("{0} and {1}", {text, items.back()}) : text;
}

// Why the locations are wrong, or empty when they are right.
std::string location_diagnosis(const uniform_reply& r, const upload_state& state) {
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < max_bones; ++i)
            for (int b = 0; b < 3; ++b)
                if (b != a && r.student[a][i] != -1 && r.student[a][i] == r.truth[b][i])
                    return tr("arrays swapped: the location of {0}[{1}] is stored as {2}",
                              {array_names[b], std::to_string(i), array_names[a]});
    for (int a = 0; a < 3; ++a) {
        bool shifted = true;
        for (int i = 0; i + 1 < max_bones && shifted; ++i) shifted = r.student[a][i] == r.truth[a][i + 1];
        if (shifted)
            return tr("the locations are off by one: element i of the array must hold the location of "
                      "\"{0}[i]\", not of [i + 1]",
                      {array_names[a]});
    }
    // What the names looked up tell, where they tell it: said once for all the arrays alike.
    std::array<name_mistake, 3> mistakes;
    for (int a = 0; a < 3; ++a) mistakes[a] = name_mistake_of(r, state, a);
    std::string text = name_diagnosis(mistakes);
    const std::string all = std::to_string(max_bones);
    std::array<bool, 3> said{};
    for (int a = 0; a < 3; ++a) {
        if (mistakes[a].kind != naming::right || said[a]) continue;
        const std::vector<int> missing = where(state.location[a], element::missing),
                               wrong = where(state.location[a], element::wrong),
                               right = where(state.location[a], element::right);
        const std::string name = array_names[a];
        if (missing.size() == max_bones)
            add(text, tr("no location for any {0}[i]: the name must be exactly \"{0}[0]\", \"{0}[1]\", ...",
                         {name}));
        if (!missing.empty() && missing.size() < max_bones) {
            // The arrays with the same elements left out, in one sentence.
            const std::vector<int> alike = arrays_where([&](int b) {
                return !said[b] && mistakes[b].kind == naming::right &&
                       where(state.location[b], element::missing) == missing &&
                       where(state.location[b], element::right) == right;
            });
            for (int b : alike) said[b] = true;
            if (right.empty())
                add(text, tr("{0} not looked up: look up all {1} elements of each array",
                             {elements_list(alike, missing), all}));
            else
                add(text, tr("{0} not looked up ({1} are): look up all {2} elements of each array",
                             {elements_list(alike, missing), elements_list(alike, right), all}));
        }
        if (!wrong.empty()) add(text, tr("wrong location for {0}[{1}]", {name, ranges(wrong)}));
    }
    return text;
}

// OpenGL's error codes (the grader's side has no OpenGL headers).
std::string gl_error_name(std::uint32_t error) {
    switch (error) {
    case 0x0500:
        return "GL_INVALID_ENUM";
    case 0x0501:
        return "GL_INVALID_VALUE";
    case 0x0502:
        return "GL_INVALID_OPERATION";
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%x", error);
    return hex;
}

// Why array `a`'s values never arrived when OpenGL refused a call on one of its elements (the
// wrong glUniform for its type), or empty.
std::string refusal(const uniform_reply& r, int a) {
    for (const refused_call& c : r.refused)
        for (int i = 0; i < max_bones; ++i)
            if (c.location == r.truth[a][i])
                return tr(
                    "OpenGL refused {0} on {1}[{2}] ({3}), so nothing was set: {1} is a {4}, set it with {5}",
                    {c.function, array_names[a], std::to_string(i), gl_error_name(c.error), array_types[a],
                     array_setters[a]});
    return "";
}

// Why the values read back are wrong, or empty when they are right (or missing only because
// their locations are).
std::string value_diagnosis(const uniform_reply& r, const std::vector<bone_pose>& sent,
                            const upload_state& state, float tol) {
    // Bones whose every part was left alone although its location is right.
    std::vector<int> skipped, uploaded;
    for (int i = 0; i < max_bones; ++i) {
        bool all_missing = true, any_missing = false;
        for (int a = 0; a < 3; ++a) {
            const bool m = state.value[a][i] == element::missing && state.location[a][i] == element::right;
            all_missing &= m;
            any_missing |= m;
        }
        if (all_missing)
            skipped.push_back(i);
        else if (!any_missing)
            uploaded.push_back(i);
    }
    if (skipped.size() == max_bones)
        return tr("nothing uploaded: call glUniform4f/3f/1f with the locations found");
    std::string text;
    if (!skipped.empty() && uploaded.empty())
        text = tr("bone {0} not uploaded: upload every bone of bone_poses, from 0 to bone_poses.size() - 1",
                  {ranges(skipped)});
    else if (!skipped.empty())
        text = tr("bone {0} not uploaded (bone {1} is): upload every bone of bone_poses, from 0 to "
                  "bone_poses.size() - 1",
                  {ranges(skipped), ranges(uploaded)});
    for (int a = 0; a < 3; ++a) {
        const std::vector<int> missing = where(state.value[a], element::missing);
        std::vector<int> unexplained;
        for (int i : missing)
            if (state.location[a][i] == element::right &&
                std::find(skipped.begin(), skipped.end(), i) == skipped.end())
                unexplained.push_back(i);
        if (const std::string refused = unexplained.empty() ? "" : refusal(r, a); !refused.empty())
            add(text, refused);
        else if (unexplained.size() == max_bones - skipped.size() && !unexplained.empty())
            add(text, a == 2 ? tr("{0} is never uploaded (scale missing)", {array_names[a]})
                             : tr("{0} is never uploaded", {array_names[a]}));
        else if (!unexplained.empty())
            add(text, tr("{0}[{1}] not uploaded", {array_names[a], ranges(unexplained)}));
    }
    // Values that were uploaded, but wrong: look for the pattern.
    bool rotation_wrong = false, translation_wrong = false, scale_wrong = false;
    for (int i = 0; i < max_bones; ++i) {
        rotation_wrong |= state.value[0][i] == element::wrong;
        translation_wrong |= state.value[1][i] == element::wrong;
        scale_wrong |= state.value[2][i] == element::wrong;
    }
    const auto every_wrong = [&](int a, auto fits) {
        bool any = false;
        for (int i = 0; i < max_bones; ++i) {
            if (state.value[a][i] != element::wrong) continue;
            any = true;
            if (!fits(i)) return false;
        }
        return any;
    };
    // The value of another bone in element i: the index is off, or one bone goes everywhere.
    for (int shift : {1, -1, 0}) {
        const auto other = [&](int i) { return shift == 0 ? 0 : i + shift; };
        const auto holds_other = [&](int i) {
            const int j = other(i);
            return j >= 0 && j < max_bones && j != i && matrix_difference(r.values[i], sent[j]) <= tol;
        };
        if ((rotation_wrong || translation_wrong || scale_wrong) && every_wrong(0, holds_other) &&
            every_wrong(1, holds_other) && every_wrong(2, holds_other)) {
            add(text,
                shift == 0
                    ? tr("every element gets the transform of bone 0: element i must get bone_poses[i]")
                    : tr("the bone index is off by one: element i gets bone_poses[i {0} 1], it must get "
                         "bone_poses[i]",
                         {shift > 0 ? "+" : "-"}));
            return text;
        }
    }
    // The whole bone_poses array sent as if it held only this array's values (glUniform4fv with a
    // count from element 0): element i gets the floats at start + components * i of the bone_pose
    // memory, from the start of the field the pointer was taken of.
    const auto flat = [&](std::size_t k) {
        const bone_pose& p = sent[k / 8 % sent.size()];
        const float floats[8] = {p.rotation.w, p.rotation.x,    p.rotation.y,    p.rotation.z,
                                 p.scale,      p.translation.x, p.translation.y, p.translation.z};
        return floats[k % 8];
    };
    const auto component = [&](int a, int i, int k) {
        const bone_pose& got = r.values[i];
        const float wxyz[4] = {got.rotation.w, got.rotation.x, got.rotation.y, got.rotation.z};
        return a == 0 ? wxyz[k] : a == 1 ? got.translation[k] : got.scale;
    };
    for (int a = 0; a < 3; ++a) {
        const int components = a == 0 ? 4 : a == 1 ? 3 : 1;
        bool one_call = false;
        for (int start = 0; start < 8 && !one_call; ++start)
            one_call = every_wrong(a, [&](int i) {
                for (int k = 0; k < components; ++k)
                    if (!near(component(a, i, k), flat(static_cast<std::size_t>(start + components * i + k)),
                              tol))
                        return false;
                return true;
            });
        if (one_call) {
            add(text,
                tr("{0} was set in one call from the bone_poses array itself: a bone_pose holds 8 floats "
                   "(rotation, scale, translation), so element i gets pieces of other bones; gather the "
                   "values into an array of {1} first, or set each element with {2}",
                   {array_names[a], array_types[a], array_setters[a]}));
            (a == 0 ? rotation_wrong : a == 1 ? translation_wrong : scale_wrong) = false;
        }
    }
    if (rotation_wrong) {
        const auto xyzw = [&](int i) { return xyzw_order(r.values[i].rotation, sent[i].rotation, tol); };
        const auto conjugate = [&](int i) {
            return same_rotation(r.values[i].rotation, glm::conjugate(sent[i].rotation), tol);
        };
        if (every_wrong(0, xyzw))
            add(text,
                tr("quaternion sent as (x, y, z, w): the shader expects (w, x, y, z), so pass q.w, q.x, "
                   "q.y, q.z"));
        else if (every_wrong(0, conjugate))
            add(text,
                tr("the rotation is sent inverted (w, -x, -y, -z): pass q.w, q.x, q.y, q.z as they are"));
        else
            add(text, tr("the rotation read back differs from the one uploaded"));
    }
    if (translation_wrong)
        add(text, tr("the translation is wrong: bone_translation[i] gets the translation of bone i"));
    if (scale_wrong) add(text, tr("the scale is wrong: bone_scale[i] gets the scale of bone i"));
    return text;
}

} // namespace

// Distinct, recognisable values per bone: every component differs, so a swap shows. The hidden
// checks shift them by an angle drawn from their seed: values the student kit never sent.
std::vector<bone_pose> stage2_transforms(const grader_config& config) {
    const float shift = config.hidden_inputs ? 0.05f + 0.001f * static_cast<float>(config.seed % 997) : 0.f;
    std::vector<bone_pose> poses;
    for (int i = 0; i < max_bones; ++i) {
        const float a = 0.1f + shift + 0.02f * static_cast<float>(i);
        const glm::quat q = glm::normalize(
            glm::quat(std::cos(a), 0.3f * std::sin(a), 0.5f * std::sin(a), 0.8f * std::sin(a)));
        poses.push_back({q,
                         1.f + 0.01f * static_cast<float>(i + 1),
                         {0.1f * static_cast<float>(i), -0.5f, 2.f + 0.03f * static_cast<float>(i)}});
    }
    return poses;
}

check_result check_stage2(const grading_context& context) {
    check_result result = start_check(context, "stage2", tr("Stage 2. Bone uniforms"));
    const std::vector<bone_pose> sent = stage2_transforms(context.config);
    fw::byte_writer request;
    put_bone_poses(request, sent);
    const task_reply reply = context.student.run(task::uniforms, request.data());
    if (!reply.ok) return errored(result, reply);
    uniform_reply r;
    try {
        r = read_reply(reply.payload);
    } catch (const wire_error& e) {
        return errored(result, reply, tr("sent a malformed reply: {0}", {e.what()}));
    }
    const float tol = context.config.tolerance.uniform_value;

    upload_state state;
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < max_bones; ++i) {
            const int got = r.student[a][i];
            state.location[a][i] = got == r.truth[a][i] ? element::right
                                   : got == -1          ? element::missing
                                                        : element::wrong;
        }
    for (int i = 0; i < max_bones; ++i) {
        const bone_pose& got = r.values[i];
        const bone_pose& want = sent[i];
        state.value[0][i] = untouched(got.rotation)                           ? element::missing
                            : same_rotation(got.rotation, want.rotation, tol) ? element::right
                                                                              : element::wrong;
        state.value[1][i] = untouched(got.translation)                               ? element::missing
                            : glm::length(got.translation - want.translation) <= tol ? element::right
                                                                                     : element::wrong;
        state.value[2][i] = untouched(got.scale)               ? element::missing
                            : near(got.scale, want.scale, tol) ? element::right
                                                               : element::wrong;
    }
    const std::size_t all = 2 * 3 * max_bones;
    // The student's own arrays, 64 elements each as the slides say: the most bones a model may have.
    const std::vector<int> other_size =
        arrays_where([&](int a) { return r.declared[a] > 0 && r.declared[a] != max_bones; });
    if (state.count(element::right) == all && other_size.empty()) return passed(result);
    bool nothing = r.names.empty(); // the skeleton looks nothing up
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < max_bones; ++i)
            nothing &= state.location[a][i] == element::missing && state.value[a][i] == element::missing;
    if (nothing) return failed(result, verdict::not_implemented, tr("not implemented yet"), {});

    std::string diagnosis = location_diagnosis(r, state);
    // Values uploaded through wrong locations land in other elements: the locations say it all.
    bool locations_wrong = false;
    for (const auto& a : state.location)
        locations_wrong |= std::count(a.begin(), a.end(), element::wrong) > 0;
    const std::string values = locations_wrong ? std::string() : value_diagnosis(r, sent, state, tol);
    if (!values.empty()) diagnosis = diagnosis.empty() ? values : tr("{0}; and {1}", {diagnosis, values});
    std::vector<int> sizes_said;
    for (int a : other_size) {
        if (std::find(sizes_said.begin(), sizes_said.end(), r.declared[a]) != sizes_said.end()) continue;
        sizes_said.push_back(r.declared[a]);
        const std::vector<int> alike = arrays_where([&](int b) { return r.declared[b] == r.declared[a]; });
        add(diagnosis,
            tr("your skinning.vert declares {0} with {1}: the slides ask for {2} elements each, as "
               "many as a model may have bones",
               {array_list(alike), plural(r.declared[a], "{0} element|{0} elements"),
                std::to_string(max_bones)}));
    }

    std::vector<std::string> details;
    for (int a = 0; a < 3 && details.empty(); ++a)
        for (int i = 0; i < max_bones; ++i)
            if (state.location[a][i] != element::right) {
                details.push_back(tr("first wrong location: {0}[{1}]: expected {2}, got {3}",
                                     {array_names[a], std::to_string(i), std::to_string(r.truth[a][i]),
                                      std::to_string(r.student[a][i])}));
                break;
            }
    for (int i = 0; i < max_bones; ++i) {
        if (state.value[0][i] == element::right && state.value[1][i] == element::right &&
            state.value[2][i] == element::right)
            continue;
        details.push_back(
            tr("first wrong value: bone {0} of {1} sent", {std::to_string(i), std::to_string(max_bones)}));
        const std::vector<std::string> lines = describe_difference(sent[i], r.values[i], tol);
        details.insert(details.end(), lines.begin(), lines.end());
        break;
    }
    failed(result, verdict::fail, diagnosis, details);
    // Elements not looked up (and so not uploaded) cost their share; anything else costs the stage:
    // a bone or an array left out of the upload spoils every frame.
    bool lookups_only = state.count(element::wrong) == 0;
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < max_bones; ++i)
            lookups_only &= state.value[a][i] != element::missing || state.location[a][i] == element::missing;
    if (lookups_only) {
        // An element the student's arrays lack cannot be set in the student's program, looked up or
        // not; an array longer than 64 costs as many elements as it is over.
        std::size_t right = state.count(element::right);
        for (int a : other_size) {
            if (r.declared[a] > max_bones) {
                right -= std::min<std::size_t>(
                    right, 2 * static_cast<std::size_t>(std::min(max_bones, r.declared[a] - max_bones)));
                continue;
            }
            for (int i = r.declared[a]; i < max_bones; ++i)
                right -= (state.location[a][i] == element::right) + (state.value[a][i] == element::right);
        }
        result.points = result.max_points * static_cast<double>(right) / static_cast<double>(all);
    }
    return result;
}

} // namespace grader
