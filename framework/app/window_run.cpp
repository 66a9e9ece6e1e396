#include "app/window_run.hpp"

#include "app/animation.hpp"
#include "app/scene_renderer.hpp"
#include "gl/image_file.hpp"

// gl/gl.hpp has the OpenGL declarations: GLFW must not include the system's GL header (on macOS
// <OpenGL/gl.h>, whose legacy declarations clash with glcorearb.h's).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace fw {
namespace {

// What the keys and the mouse change; everything else is derived per frame.
struct view_state {
    orbit_camera camera;
    draw_options draw;
    double time = 0.0;
    bool paused = false;
    int static_pose = -1;          // -1: the animation; k: poses[k] alone (stage 1)
    int pose_count = 0;            // of the model: keys past its last pose do nothing
    bool dual_quaternions = false; // D: stage 6's skinning, switched to before the next frame
    bool dragging = false;
    double last_x = 0.0, last_y = 0.0;
};

view_state& state_of(GLFWwindow* window) {
    return *static_cast<view_state*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    view_state& s = state_of(window);
    const float step = 0.08f;
    switch (key) {
    case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_SPACE:
        s.paused = !s.paused;
        break;
    case GLFW_KEY_LEFT:
        s.camera.orbit(-step, 0.f);
        break;
    case GLFW_KEY_RIGHT:
        s.camera.orbit(step, 0.f);
        break;
    case GLFW_KEY_UP:
        s.camera.orbit(0.f, step);
        break;
    case GLFW_KEY_DOWN:
        s.camera.orbit(0.f, -step);
        break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
        s.camera.zoom(0.9f);
        break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        s.camera.zoom(1.1f);
        break;
    case GLFW_KEY_COMMA:
        s.time = advance_time(s.time, -0.1);
        break;
    case GLFW_KEY_PERIOD:
        s.time = advance_time(s.time, 0.1);
        break;
    case GLFW_KEY_S:
        s.draw.skeleton = !s.draw.skeleton;
        break;
    case GLFW_KEY_D:
        s.dual_quaternions = !s.dual_quaternions;
        break;
    case GLFW_KEY_W:
        s.draw.wireframe = !s.draw.wireframe;
        break;
    case GLFW_KEY_0:
        s.static_pose = -1;
        break;
    default:
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && key - GLFW_KEY_1 < s.pose_count)
            s.static_pose = key - GLFW_KEY_1;
    }
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    view_state& s = state_of(window);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    s.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &s.last_x, &s.last_y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    view_state& s = state_of(window);
    if (!s.dragging) return;
    s.camera.orbit(static_cast<float>(x - s.last_x) * 0.01f, static_cast<float>(y - s.last_y) * 0.01f);
    s.last_x = x, s.last_y = y;
}

void on_scroll(GLFWwindow* window, double, double dy) {
    state_of(window).camera.zoom(std::pow(0.9f, static_cast<float>(dy)));
}

// Owns the GLFW library and the window, so that every way out of run_window cleans up.
struct glfw_window {
    GLFWwindow* handle = nullptr;
    glfw_window(const std::string& title) {
        glfwSetErrorCallback([](int, const char* text) { std::cerr << "GLFW: " << text << '\n'; });
        if (!glfwInit())
            throw std::runtime_error("cannot start GLFW (is there a display? headless: use --render)");
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, 4);
        handle = glfwCreateWindow(1024, 768, title.c_str(), nullptr, nullptr);
        if (!handle) {
            glfwTerminate();
            throw std::runtime_error("cannot open an OpenGL 3.3 core window");
        }
        glfwMakeContextCurrent(handle);
        glfwSwapInterval(1);
        load_gl_functions(glfwGetProcAddress);
    }
    ~glfw_window() {
        glfwDestroyWindow(handle);
        glfwTerminate();
    }
};

image read_window(int width, int height) {
    image result{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, result.rgba.data());
    flip_rows(result);
    return result;
}

} // namespace

int run_window(const model& m, const app_options& options, const std::string& title) {
    // Before the window opens, so that the mistake is told even without a display.
    if (options.pose && *options.pose >= static_cast<int>(m.poses.size()))
        throw std::runtime_error("--pose " + std::to_string(*options.pose) + ": the model has " +
                                 std::to_string(m.poses.size()) + " poses, 0 to " +
                                 std::to_string(m.poses.size() - 1));
    glfw_window window(title);
    scene_renderer renderer(m, {options.vertex_shader, options.dq_vertex_shader}, options.dual_quaternions,
                            options.shader_dir);

    view_state state;
    state.draw = {options.skeleton, options.wireframe};
    state.pose_count = static_cast<int>(m.poses.size());
    state.static_pose = options.pose.value_or(-1);
    state.dual_quaternions = options.dual_quaternions;
    glfwSetWindowUserPointer(window.handle, &state);
    glfwSetKeyCallback(window.handle, on_key);
    glfwSetMouseButtonCallback(window.handle, on_mouse_button);
    glfwSetCursorPosCallback(window.handle, on_cursor);
    glfwSetScrollCallback(window.handle, on_scroll);

    const double start = glfwGetTime();
    double last = start, fps_start = start;
    int frame = 0, fps_frames = 0;
    double fps = 0.0;
    while (!glfwWindowShouldClose(window.handle)) {
        const double now = glfwGetTime();
        if (!state.paused) state.time = advance_time(state.time, now - last);
        last = now;

        if (state.dual_quaternions != renderer.dual_quaternions()) try {
                renderer.use_dual_quaternions(state.dual_quaternions);
            } catch (const std::exception& e) { // a shader that does not compile: told, and drawn as before
                std::cerr << e.what() << '\n';
                state.dual_quaternions = renderer.dual_quaternions();
            }

        int width = 0, height = 0;
        glfwGetFramebufferSize(window.handle, &width, &height);
        if (width > 0 && height > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, width, height);
            const float t = static_cast<float>(state.time);
            renderer.draw(state.static_pose >= 0 ? static_pose(m, state.static_pose) : animate(m, t),
                          state.camera, width, height, state.draw);
        }
        ++frame, ++fps_frames;
        const bool last_frame = options.frames && frame >= *options.frames;
        if (last_frame && !options.screenshot.empty())
            write_image(options.screenshot, read_window(width, height));
        glfwSwapBuffers(window.handle);
        glfwPollEvents();

        if (now - fps_start >= 0.5) {
            fps = fps_frames / (now - fps_start);
            fps_start = now, fps_frames = 0;
            char text[160];
            const std::string shown =
                state.static_pose >= 0 ? "pose " + std::to_string(state.static_pose) : "t = ";
            std::snprintf(text, sizeof text, "%s - %s%s - %s - %.0f fps%s", title.c_str(), shown.c_str(),
                          state.static_pose >= 0 ? "" : std::to_string(state.time).substr(0, 5).c_str(),
                          renderer.dual_quaternions() ? "dual quaternions" : "linear blend", fps,
                          state.paused ? " - paused" : "");
            glfwSetWindowTitle(window.handle, text);
        }
        if (last_frame) break;
    }
    if (options.frames) std::printf("rendered %d frames, %.1f fps\n", frame, frame / (glfwGetTime() - start));
    return 0;
}

} // namespace fw
