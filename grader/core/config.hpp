#pragma once
// What the grader checks and how strictly: points per stage, the set times, tolerances, the image
// size and the limits of the child processes. Defaults here; a JSON file may override any of them
// (grader/config/default.json lists them all, with their meaning in grader/README.md).

#include "sandbox/child_process.hpp"
#include "sandbox/sandbox.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

struct tolerances {
    float bone_matrix = 1e-4f;     // stage 1: largest difference of one entry of the 4x4 bone matrices
    float uniform_value = 1e-6f;   // stage 2: a uniform read back against the value sent
    float vertex_position = 1e-4f; // stage 3: distance between a skinned position and the reference's
    float vertex_normal = 1e-3f;   // stage 3: distance between unit normals
    float parameter = 1e-4f;       // stage 4: the interpolation parameter t
    float interpolated = 1e-4f;    // stage 4: entries of the interpolated bone matrix
    float easing = 1e-4f;          // stage 5: ease(t) against the reference's
    float image_channel = 0.1f;    // images: a channel may differ by this (of 1) from its neighbourhood
    int image_neighbourhood = 1;   // images: a pixel may match any reference pixel this far away
    float image_failing_fraction = 0.002f; // images: the fraction of pixels allowed to fail
};

// The instructor's hidden checks, graded with the reference at hand only: every check again on
// inputs that the student kit's golden data does not hold (other set times, random poses and
// transforms drawn from `seed`) and on other models. The settings live in
// grader/config/hidden.json, which the kit leaves out; built in, there are none.
struct hidden_settings {
    bool enabled = false;
    std::vector<float> times, image_times;
    int random_poses = 6;
    std::uint32_t seed = 0;
    std::vector<std::filesystem::path> models; // other model folders, relative to the project
    std::map<std::string, double> points{{"stage1", 10}, {"stage2", 7.5}, {"stage3", 12.5},
                                         {"stage4", 10}, {"stage5", 5},   {"images", 5}};
    std::map<std::string, double> bonus{{"stage6", 5}}; // a bonus stage's hidden check, when it is graded
    bool details = true; // whether console and report.md show their details (report.json always does)
};

struct grader_config {
    std::map<std::string, double> points{{"stage1", 20}, {"stage2", 15}, {"stage3", 25},
                                         {"stage4", 20}, {"stage5", 10}, {"images", 10}};
    // Bonus stages: graded only with points above 0, which add to the total but not to the maximum.
    // Stage 6, dual-quaternion skinning, is off by default (grader/config/stage6.json turns it on).
    std::map<std::string, double> bonus{{"stage6", 0}};
    bool graded(const std::string& bonus_stage) const { return bonus.at(bonus_stage) > 0; }
    // Set times for stage 4 and for images: fractions, exact integers, the wrap from the last pose
    // to the first, and a time many loops later.
    std::vector<float> times{0.f, 0.35f, 1.f, 2.5f, 3.75f, 5.f, 5.6f, 6.f, 13.25f, 1000.4f};
    std::vector<float> image_times{0.3f, 1.65f, 3.5f, 5.5f, 8.25f}; // the last one after a wrap-around
    int random_poses = 6;      // stage 1 and 3: random poses besides the six of the model
    std::uint32_t seed = 2021; // for the random poses: the same every run
    int image_width = 192, image_height = 192;
    tolerances tolerance;
    process_limits stage_limits; // each stage's child process
    process_limits compile_limits{.wall_seconds = 180.0,
                                  .cpu_seconds = 60,
                                  .memory_bytes = 2048u << 20,
                                  .processes = 256,
                                  .file_bytes = 256u << 20,
                                  .output_bytes = 256u << 10,
                                  .reply_bytes = 0};
    sandbox_settings sandbox;
    hidden_settings hidden;
    // Not a key of the file: set for the hidden checks' own gradings, where stage 2 uploads and
    // stage 4 interpolates transforms drawn from `seed` besides (or instead of) the fixed ones.
    bool hidden_inputs = false;
    // Not a key of the file either: the images check also draws the animation strip of the HTML
    // report (grade --html; a class's grading), about 0.4 s more per submission on two cores.
    bool animation_strip = false;
};

// Reads a JSON config over the defaults; throws grader_error naming the file and the key for an
// unknown key, a value of the wrong type or out of its range (a negative time, a tolerance below
// zero, a limit of zero...), so that a typo never passes silently. One line: "file: key: what".
// A number must fit its setting as it is: a whole number written as one for counts, sizes and the
// seed (no 2.5, no 192.0, no true for 1), within float's range for a float.
// `base`: the settings the file changes (the defaults, or grader/config/hidden.json's).
grader_config load_config(const std::filesystem::path& file, const grader_config& base = {});

// The same on a config's text already in memory (the fuzz target uses this); `name` stands for the
// file's path in the messages.
grader_config parse_config(std::string_view text, const std::string& name, const grader_config& base = {});

} // namespace grader
