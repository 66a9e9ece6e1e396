#include "runner/tasks.hpp"

#include "app/animation.hpp"
#include "app/scene_renderer.hpp"
#include "gl/headless_context.hpp"
#include "gl/render_target.hpp"
#include "gl/shader.hpp"
#include "gl/vertex_capture.hpp"
#include "model/load_model.hpp"
#include "runner/bone_uniforms.hpp"
#include "runner/uniform_calls.hpp"
#include "runner/wire.hpp"
#include "stages.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <memory>

namespace grader {
namespace {

constexpr std::uint32_t max_items = 100000; // no request of the grader's is larger

model load(const task_context& context) {
    try {
        return fw::load_model(context.model_dir);
    } catch (const std::exception& e) {
        throw machine_failure(e.what());
    }
}

std::unique_ptr<fw::headless_context> make_context() {
    try {
        return std::make_unique<fw::headless_context>();
    } catch (const std::exception& e) {
        throw machine_failure(e.what());
    }
}

std::uint32_t count(wire_reader& in) {
    const std::uint32_t n = in.u32();
    if (n > max_items) throw runner_failure("request of " + std::to_string(n) + " items");
    return n;
}

// Stage 1: the student's composition of each pose sent.
std::string compose(const task_context& context, wire_reader& in) {
    const model m = load(context);
    fw::byte_writer out;
    const std::uint32_t n = count(in);
    out.u32(n);
    for (std::uint32_t k = 0; k < n; ++k) put_bone_poses(out, compose_pose(m.bones, in.poses(max_bones)));
    return out.data();
}

// The student's vertex shader linked with the course's fragment shader, as the program draws it
// (its outputs must match what the fragment shader reads). Throws shader_failure.
struct student_program {
    GLuint program = 0;
    bool drawn =
        true; // whether the shader writes gl_Position: transform feedback cannot capture it otherwise
};

student_program link_student_shader(const task_context& context) {
    try {
        const std::string source = fw::read_text_file(context.vertex_shader);
        const std::string name = context.vertex_shader.filename().string();
        // Linked with the course's fragment shader, as the program draws it: its outputs must
        // match what the fragment shader reads.
        const std::filesystem::path fragment = context.source_dir / "shaders/shading.frag";
        const std::string fragment_source = fw::read_text_file(fragment);
        const auto linked = [&](const std::vector<const char*>& varyings) {
            return fw::link_program(
                {fw::compile_shader(GL_VERTEX_SHADER, source, name),
                 fw::compile_shader(GL_FRAGMENT_SHADER, fragment_source, fragment.filename().string())},
                name, varyings);
        };
        try {
            return {linked(fw::capture_varyings), true};
        } catch (const fw::shader_error&) {
            // Where the shader links without gl_Position, that is its only fault here: the grader
            // says so, and judges the rest. Otherwise this link's errors are the shader's own.
            return {linked(fw::capture_varyings_without_clip), false};
        }
    } catch (const std::exception& e) {
        throw shader_failure(e.what());
    }
}

// How many elements the student's own shader gives each bone array (the slides ask for 64): 0 for
// an array it does not have or does not use, -1 for all three when it does not compile (stage 3
// says why).
std::array<GLint, 3> declared_sizes(const task_context& context) {
    std::array<GLint, 3> sizes{0, 0, 0};
    GLuint program = 0;
    try {
        program = link_student_shader(context).program;
    } catch (const shader_failure&) {
        return {-1, -1, -1};
    }
    GLint active = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &active);
    const char* arrays[3] = {"bone_rotation", "bone_translation", "bone_scale"};
    for (GLint k = 0; k < active; ++k) {
        char name[128] = "";
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, static_cast<GLuint>(k), sizeof name, &length, &size, &type, name);
        const std::string found(name, static_cast<std::size_t>(length));
        for (int a = 0; a < 3; ++a)
            if (found == arrays[a] || found == std::string(arrays[a]) + "[0]") sizes[a] = size;
    }
    glDeleteProgram(program);
    return sizes;
}

// Stage 2: the student looks up the locations in the grader's probe program and uploads known
// transforms, watched (runner/uniform_calls.hpp); the grader reads the uniforms back through its
// own locations. Then the sizes of the arrays in the student's own shader.
std::string uniforms(const task_context& context, wire_reader& in) {
    const auto gl = make_context();
    const std::vector<bone_pose> poses = in.poses(max_bones);
    const std::filesystem::path probe = context.source_dir / "grader/shaders/uniform_probe.vert";
    GLuint program = 0;
    try {
        const GLuint vs = fw::compile_shader(GL_VERTEX_SHADER, fw::read_text_file(probe), probe.string());
        program = fw::link_program({vs}, probe.string(), fw::capture_varyings);
    } catch (const std::exception& e) {
        throw runner_failure(e.what());
    }
    glUseProgram(program);
    const bone_uniform_locations truth = grader_bone_uniforms(program);
    fill_bone_uniforms(truth, sentinel_pose(), max_bones); // what is not uploaded stays recognisable

    bone_uniform_locations student;
    const uniform_calls calls = watch_uniform_calls([&] {
        student = find_bone_uniforms(program);
        upload_bone_uniforms(student, poses);
    });

    fw::byte_writer out;
    for (const auto* table : {&student.rotation, &student.translation, &student.scale})
        for (GLint location : *table) out.i32(location);
    for (const auto* table : {&truth.rotation, &truth.translation, &truth.scale})
        for (GLint location : *table) out.i32(location);
    for (int i = 0; i < max_bones; ++i) put_bone_pose(out, read_bone_uniform(program, truth, i));
    put_uniform_calls(out, calls);
    for (GLint size : declared_sizes(context)) out.i32(size);
    return out.data();
}

// Stage 3: the student's vertex shader on every vertex of the model, for each set of transforms
// sent, with the grader's own uniform upload and matrices: its `position`, `normal` and
// `gl_Position` at the vertices asked for (their indices, after the matrices). The reply: the
// counts of sets and of those vertices, whether gl_Position is written, then each asked vertex of
// each set (gl_Position zero where it is not written).
std::string skinning(const task_context& context, wire_reader& in) {
    const model m = load(context);
    const auto gl = make_context();
    const glm::mat4 model_matrix = in.mat4(), view = in.mat4(), projection = in.mat4();
    std::vector<std::uint32_t> asked(count(in));
    for (std::uint32_t& i : asked)
        if ((i = in.u32()) >= m.skin.vertices.size())
            throw runner_failure("vertex " + std::to_string(i) + " asked of " +
                                 std::to_string(m.skin.vertices.size()));

    const auto [program, drawn] = link_student_shader(context);
    const fw::gpu_mesh mesh(m.skin);
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "model"), 1, GL_FALSE, glm::value_ptr(model_matrix));
    glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, glm::value_ptr(projection));
    const bone_uniform_locations locations = grader_bone_uniforms(program);

    fw::byte_writer out;
    const std::uint32_t sets = count(in);
    out.u32(sets);
    out.u32(static_cast<std::uint32_t>(asked.size()));
    out.u32(drawn ? 1 : 0);
    for (std::uint32_t k = 0; k < sets; ++k) {
        const std::vector<bone_pose> poses = in.poses(max_bones);
        fill_bone_uniforms(locations, poses);
        const std::vector<fw::captured_vertex> all = fw::capture_vertices(mesh, drawn);
        for (const std::uint32_t i : asked) {
            const fw::captured_vertex& v = all[i];
            out.vec3(v.position), out.vec3(v.normal), put_vec4(out, v.clip);
        }
    }
    return out.data();
}

// Stage 4: choose_poses at each time sent.
std::string choose(wire_reader& in) {
    const int pose_count = in.i32();
    const std::uint32_t n = count(in);
    fw::byte_writer out;
    for (std::uint32_t k = 0; k < n; ++k) {
        const pose_blend b = choose_poses(in.f32(), pose_count);
        out.i32(b.current), out.i32(b.next), out.f32(b.t);
    }
    return out.data();
}

// Stage 4: interpolate on each (a, b, t) sent.
std::string interpolate_pairs(wire_reader& in) {
    const std::uint32_t n = count(in);
    fw::byte_writer out;
    for (std::uint32_t k = 0; k < n; ++k) {
        const bone_pose a = in.pose(), b = in.pose();
        put_bone_pose(out, interpolate(a, b, in.f32()));
    }
    return out.data();
}

// Stage 5: ease at each parameter sent.
std::string ease_samples(wire_reader& in) {
    const std::uint32_t n = count(in);
    fw::byte_writer out;
    for (std::uint32_t k = 0; k < n; ++k) out.f32(ease(in.f32()));
    return out.data();
}

// End to end: the student's stages 1, 2, 4, 5 and shader together, as the student's program draws
// at a time; or, for the reference, at poses and a parameter the grader chose (the student's rate
// and easing, checks/images.cpp). Each frame's reply starts with the poses and parameters used.
// Where choose_poses gave a pose the model does not have, there is nothing to draw: the frame is
// left black and the grader names the poses, so the other frames still count.
std::string frames(const task_context& context, wire_reader& in) {
    const model m = load(context);
    const auto gl = make_context();
    const int width = in.i32(), height = in.i32();
    if (width < 16 || height < 16 || width > 4096 || height > 4096) throw runner_failure("bad image size");
    std::unique_ptr<fw::scene_renderer> renderer;
    try {
        renderer = std::make_unique<fw::scene_renderer>(m, fw::skinning_shaders{context.vertex_shader, {}},
                                                        false, context.source_dir / "shaders");
    } catch (const fw::shader_error& e) {
        throw shader_failure(e.what());
    }
    fw::render_target target(width, height);
    const fw::orbit_camera camera;
    const std::uint32_t n = count(in);
    fw::byte_writer out;
    for (std::uint32_t k = 0; k < n; ++k) {
        pose_blend blend;
        float eased = 0;
        switch (static_cast<frame_kind>(in.u32())) {
        case frame_kind::at_time:
            blend = choose_poses(in.f32(), static_cast<int>(m.poses.size()));
            eased = ease(blend.t);
            break;
        case frame_kind::at_blend:
            blend.current = in.i32(), blend.next = in.i32(), blend.t = in.f32();
            eased = ease(blend.t);
            break;
        case frame_kind::at_eased_blend:
            blend.current = in.i32(), blend.next = in.i32(), blend.t = in.f32();
            eased = in.f32();
            break;
        default:
            throw runner_failure("unknown kind of frame");
        }
        out.i32(blend.current), out.i32(blend.next), out.f32(blend.t), out.f32(eased);
        const int poses = static_cast<int>(m.poses.size());
        if (blend.current < 0 || blend.current >= poses || blend.next < 0 || blend.next >= poses) {
            std::string black(static_cast<std::size_t>(width) * height * 4, '\0');
            for (std::size_t alpha = 3; alpha < black.size(); alpha += 4) black[alpha] = '\xff';
            out.bytes(black);
            continue;
        }
        target.bind();
        renderer->draw(fw::blend_poses(m, blend.current, blend.next, eased), camera, width, height, {});
        const fw::image img = target.read();
        out.bytes(std::string(img.rgba.begin(), img.rgba.end()));
    }
    return out.data();
}

} // namespace

std::string run_task(task t, const task_context& context, const std::string& request) {
    wire_reader in(request);
    std::string reply;
    switch (t) {
    case task::compose:
        reply = compose(context, in);
        break;
    case task::uniforms:
        reply = uniforms(context, in);
        break;
    case task::skinning:
        reply = skinning(context, in);
        break;
    case task::choose:
        reply = choose(in);
        break;
    case task::interpolate:
        reply = interpolate_pairs(in);
        break;
    case task::ease:
        reply = ease_samples(in);
        break;
    case task::frames:
        reply = frames(context, in);
        break;
    default:
        throw runner_failure("unknown task " + std::to_string(static_cast<unsigned>(t)));
    }
    in.expect_end();
    return reply;
}

} // namespace grader
