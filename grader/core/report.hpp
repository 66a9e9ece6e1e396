#pragma once
// What grading produces: one result per check, in the order the slides teach the stages.
// The report writers (console, JSON, JUnit, Markdown) only read these.

#include <cstdint>
#include <string>
#include <vector>

namespace grader {

enum class verdict {
    pass,            // matches the reference within the stated tolerance
    fail,            // runs, but gives wrong results
    not_implemented, // still returns the skeleton's neutral value
    error,           // the grader could not run the check (error_cause says why): never the student's fault
};

const char* to_string(verdict v);

// Whose fault an error is. A fault of the student's code (it does not compile, crashes, throws,
// loops, hits a limit, returns what cannot be used) is a fail, never an error.
enum class error_cause {
    none,       // not an error
    grader,     // the grader's own code: its runner failed, or sent a reply it cannot read
    machine,    // the machine: a child process or the compiler cannot start, no OpenGL context
    submission, // nothing to grade (a class's row): the two files are not there, the archive was refused
};

const char* to_string(error_cause c); // "grader", "machine", "submission"; "" for none

// What the HTML report draws besides the words (report/html_report.hpp); the checks fill in what
// they measured, the other writers leave it out or list it.

// A bone or vertex the student got most wrong (stages 1 and 3), largest first.
struct worst_case {
    std::string where; // "bone 12 (parent 3), worst in poses[2]"
    double error = 0;  // its largest difference from the reference's
};

// A set time of the images check: its three pictures, relative to the report's folder.
struct frame_picture {
    float time = 0;
    std::string reference, student, diff; // "images/reference_t_0.300.png"
    double differing = 0;                 // the share of the pixels that differ
    bool matches = true;                  // within the share allowed
};

// One frame of the animation strip (the reference's cycle, drawn small), both programs at one time.
struct strip_picture {
    float time = 0;
    std::string reference, student;
};

// The student's function against the reference's at the same inputs: stage 5's easing.
struct sampled_curve {
    std::vector<float> x, reference, student;
};

struct check_result {
    std::string id;      // "stage1", ..., "stage5", "images": stable, for machines
    std::string title;   // "Stage 1. Static pose": the slides' words, for people
    double points = 0.0; // earned
    double max_points = 0.0;
    verdict outcome = verdict::error;
    std::string diagnosis;            // one line in the student's terms
    std::vector<std::string> details; // where it first goes wrong: expected and got
    // What the grader saw that is not a fault, whatever the verdict: which of the choices the
    // slides leave open the student took ("easing: smootherstep", "pose rate: 2 poses per time unit").
    std::vector<std::string> notes{};
    // An instructor's check on inputs the student kit never sees (grading/hidden_checks.hpp).
    bool hidden = false;
    // A bonus stage's check (stage 6): its points add to the total, its maximum not to the report's.
    bool bonus = false;
    std::vector<worst_case> worst{};       // stages 1 and 3, when they fail: at most 5
    std::vector<frame_picture> frames{};   // the images check
    std::vector<strip_picture> strip{};    // the images check
    sampled_curve curve{};                 // stage 5
    error_cause cause = error_cause::none; // verdict::error only
};

// The model the submission was graded on (grade --model), for whoever reads the grade later.
struct model_summary {
    std::string folder; // as given to --model, or assets/human; empty: none was loaded
    int bones = 0, poses = 0, vertices = 0;
    // "assets/short_human (55 bones, 8 poses, 10222 vertices)", for the reports people read.
    std::string text() const;
};

// What the hidden checks asked, so that a grade can be reproduced (and a seed drawn again).
struct hidden_summary {
    bool graded = false;
    std::uint32_t seed = 0;
    int random_poses = 0;
    std::vector<float> times, image_times;
    std::vector<std::string> models;
    bool details = true; // whether console and report.md show the hidden checks' details
    // "seed 7207, 6 random poses, 7 set times, 3 image times; also on assets/short_human"
    std::string text() const;
};

struct grade_report {
    std::string submission; // the folder graded, as given
    model_summary model;
    // "reference": graded against the reference run beside it; "public": against its recorded
    // answers (the student kit's golden data), which gives the same points and diagnoses.
    std::string mode = "reference";
    std::vector<check_result> checks; // the public checks, then the hidden ones
    hidden_summary hidden;
    std::vector<std::string> ignored_files; // files in the submission folder that were not used
    std::vector<std::string> protections;   // what confined the student's code (sandbox.hpp)
    double points() const;                  // bonus points included
    double max_points() const;              // without the bonus stages': 100 of 100 passes every stage
    // Every check but the bonus stages' passed.
    bool all_passed() const;
};

} // namespace grader
