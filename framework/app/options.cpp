#include "app/options.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <locale>
#include <sstream>

namespace fw {
namespace {

float parse_float(const std::string& text, const std::string& flag) {
    // Not std::from_chars: Apple's libc++ has no float overload of it before macOS 26, and the
    // window program builds there. The classic locale, so that "1.5" means 1.5 whatever the user's.
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    float value = 0.f;
    const bool whole = !text.empty() && !std::isspace(static_cast<unsigned char>(text.front())) &&
                       (in >> value) && in.peek() == std::char_traits<char>::eof();
    if (!whole || !std::isfinite(value)) throw usage_error(flag + ": '" + text + "' is not a number");
    return value;
}

int parse_int(const std::string& text, const std::string& flag, int min, int max) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < min || value > max)
        throw usage_error(flag + ": '" + text + "' is not a whole number from " + std::to_string(min) +
                          " to " + std::to_string(max));
    return value;
}

std::vector<float> parse_times(const std::string& text, const std::string& flag) {
    std::vector<float> times;
    std::istringstream items(text);
    std::string item;
    while (std::getline(items, item, ',')) {
        times.push_back(parse_float(item, flag));
        // As in the window (fw::advance_time): a student's choose_poses need not handle a negative time.
        if (times.back() < 0.f)
            throw usage_error(flag + ": '" + item + "' is negative; the animation starts at 0");
    }
    if (times.empty()) throw usage_error(flag + ": give at least one time, e.g. 0,1.5,2.25");
    return times;
}

void parse_size(const std::string& text, app_options& options) {
    const auto x = text.find('x');
    if (x == std::string::npos) throw usage_error("--size: '" + text + "' is not WIDTHxHEIGHT, e.g. 512x512");
    options.width = parse_int(text.substr(0, x), "--size", 16, 8192);
    options.height = parse_int(text.substr(x + 1), "--size", 16, 8192);
}

// A build configured with SKINNING_WINDOW_ONLY has neither OSMesa nor OpenImageIO
// (framework/CMakeLists.txt): the flags that write images are refused before anything opens,
// rather than after the window has run.
void need_image_files(const std::string& flag) {
    if (!SKINNING_HEADLESS)
        throw usage_error("this build has no headless rendering and writes no images (configured with "
                          "SKINNING_WINDOW_ONLY); build without it to use " +
                          flag);
}

} // namespace

app_options parse_options(const std::vector<std::string>& args) {
    app_options options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        // Flags with a value take the next argument.
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw usage_error(flag + " needs a value");
            return args[++i];
        };
        if (flag == "--help" || flag == "-h")
            options.help = true;
        else if (flag == "--render") {
            need_image_files(flag);
            options.render_times = parse_times(value(), flag);
        } else if (flag == "--render-poses") {
            need_image_files(flag);
            options.render_poses = true;
        } else if (flag == "--size")
            parse_size(value(), options);
        else if (flag == "--out")
            options.out_dir = value();
        else if (flag == "--pose")
            options.pose =
                parse_int(value(), flag, 0, 1000); // the model's count is checked once it is loaded
        else if (flag == "--frames")
            options.frames = parse_int(value(), flag, 1, 1000000);
        else if (flag == "--screenshot") {
            need_image_files(flag);
            options.screenshot = value();
        } else if (flag == "--skeleton")
            options.skeleton = true;
        else if (flag == "--wireframe")
            options.wireframe = true;
        else if (flag == "--assets")
            options.assets = value();
        else if (flag == "--shader")
            options.vertex_shader = value();
        else if (flag == "--dq-shader")
            options.dq_vertex_shader = value();
        else if (flag == "--skinning") {
            const std::string& way = value();
            if (way != "lbs" && way != "dq")
                throw usage_error(
                    "--skinning: '" + way +
                    "' is neither lbs (linear blend, stage 3) nor dq (dual quaternions, stage 6)");
            options.dual_quaternions = way == "dq";
        } else
            throw usage_error("unknown argument '" + flag + "'");
    }
    if (options.headless() && (options.frames || !options.screenshot.empty() || options.pose))
        throw usage_error(
            "--render/--render-poses are headless; --frames, --screenshot and --pose are for the window");
    return options;
}

std::string usage(const std::string& program) {
    // Only what this build can do is offered (need_image_files).
    const std::string headless =
        SKINNING_HEADLESS
            ? R"(Headless (OSMesa, no display needed):
  --render T1,T2,...   render these times to PNG files (time 1.5 = halfway from poses[1] to poses[2])
  --render-poses       render each of the model's static poses (stage 1 only) to PNG files
  --size WxH           image size (default 512x512)
  --out DIR            output folder (default renders)
)"
            : R"(Headless rendering (--render, --render-poses) and --screenshot: not in this build, which
was configured with SKINNING_WINDOW_ONLY (no OSMesa, no OpenImageIO).
)";
    const std::string screenshot =
        SKINNING_HEADLESS ? "  --screenshot FILE    save the last frame to FILE (PNG)\n" : "";
    return "usage: " + program + R"( [options]

With no options: open a window and play the animation.
Window keys: mouse drag or arrow keys orbit, scroll or +/- zoom, space pause, , and . step the time,
1-9 show static pose poses[0]..poses[8] (as many as the model has), 0 back to the animation,
S skeleton, W wireframe, D dual-quaternion skinning (stage 6) on and off, Esc quit.

)" + headless +
           R"(Window:
  --pose K             start on static pose poses[K] (0 to the model's last pose)
  --frames N           render N frames, then exit
)" + screenshot +
           R"(Both:
  --skeleton           draw the skeleton over the mesh
  --wireframe          draw the mesh as wireframe
  --assets DIR         the model's folder (default: the project's assets/human): skeleton.bin or
                       bones.bin, mesh.bin or human.bin, pose_0.bin, pose_1.bin, ... (assets/FORMAT.md)
  --skinning lbs|dq    linear blend skinning (stage 3, the default) or dual quaternions (stage 6)
  --shader FILE        stage 3's skinning vertex shader (default: this program's own)
  --dq-shader FILE     stage 6's (default: this program's own)
  --help               this text
)";
}

} // namespace fw
