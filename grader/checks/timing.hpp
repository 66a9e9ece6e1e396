#pragma once
// The two choices stages 4 and 5 leave to the student — how fast the poses follow each other
// ("somehow from the time, for example floor(time)") and which easing function ("some easing
// function, for example 3t^2 - 2t^3") — found from the student's own answers. Stage 4 and 5 grade
// them; the images check renders the reference with the same choices, so that a valid choice is
// never punished twice.

#include "checks/context.hpp"
#include "stages.hpp" // pose_blend

#include <optional>
#include <string>
#include <vector>

namespace grader {

// ---- The easing (stage 5) ---------------------------------------------------------------------

// The parameters ease() is asked at: 1,001 points of [0, 1], then the fractions of the set times.
std::vector<float> easing_parameters(const grader_config& config);
inline constexpr std::size_t dense_easing_samples = 1001; // the first ones of easing_parameters

// One property an easing must have, and where it first fails.
struct easing_fault {
    std::string diagnosis; // "goes backwards: ..."
    std::string detail;    // the first sample where it fails, with the numbers
};

// The known easings' values at some parameters, as the mistake models give them (easing_ways in
// checks/mistake_models.hpp): by easing, in the order of the names analyse_easing gives, then by
// parameter.
struct known_easings {
    std::vector<float> parameters;
    std::vector<std::vector<double>> values;
};
// `models`: the grading_context's reference, which answers the mistake models too.
known_easings ask_known_easings(const task_source& models, const std::vector<float>& parameters);

// The name of the known easing (one of those analyse_easing names) that `values` are of
// `parameters` (each one of `known`'s), each within `tolerance`; empty for none.
std::string known_easing_of(const known_easings& known, const std::vector<float>& parameters,
                            const std::vector<float>& values, float tolerance);

struct easing_analysis {
    bool identity = false;            // ease(t) = t everywhere: no easing yet
    std::vector<easing_fault> faults; // ends, finite, range, monotone, no jumps: any of them fails it
    bool slows_at_start = false;      // leaves the current pose slowly: slope near 0 below linear
    bool slows_at_end = false;        // arrives at the next pose slowly: slope near 1 below linear
    double start_slope = 0, end_slope = 0;
    std::string known; // "smoothstep 3t^2 - 2t^3" when it matches a known easing, else empty
    // Every property holds: the images may use this easing for the reference too.
    bool valid() const { return !identity && faults.empty() && slows_at_start && slows_at_end; }
};

// `values[i]` is the student's ease(`parameters[i]`); the first dense_easing_samples are i / 1000.
// `known`: the known easings at `parameters`.
easing_analysis analyse_easing(const std::vector<float>& parameters, const std::vector<float>& values,
                               float tolerance, const known_easings& known);

// ---- The pose rate (stage 4) ------------------------------------------------------------------

// The times choose_poses is asked at: a few small ones that tell the rate, two around the wrap from
// the last pose to the first, then the set times.
std::vector<float> rate_times(const grader_config& config, int pose_count);

// The poses and parameter at `time` for `rate` poses per time unit: current = floor(rate * time)
// mod pose_count, next the one after it, t the fraction. Computed in double precision.
pose_blend blend_at(double rate, float time, int pose_count);

// blend_at, on the side of a whole number that `got` took when rate * time lies within float
// noise of one (float 0.7f * 10 is 7 exactly, the double product 6.99999988): current 1 with t 0
// is then as right as current 0 with t 0.99999988.
pose_blend expected_blend(double rate, float time, int pose_count, const pose_blend& got, float tolerance);

// How far from the exact fraction a float computation of rate * time may land.
float parameter_tolerance(double rate, float time, float tolerance);

struct pose_rate {
    bool constant = false; // every (current, t) answer fits floor(rate * time) and its fraction
    double rate = 1;       // poses per time unit; 1 (the slides' example) when no rate fits
};

// The rate the student's choose_poses answers fit, if one does. `next` is not looked at: a wrong
// next pose is its own mistake, at any rate.
pose_rate find_pose_rate(const std::vector<float>& times, const std::vector<pose_blend>& answers,
                         int pose_count, float tolerance);

// The rates, each with the count its current pose wraps around at, that the answers fit when
// read the right way (current + t) or one of the wrong ways stage 4 names (t reversed, t the time
// itself, the current pose alone): first a valid rate (the model's count), then a count written into the
// code, no wrap at all, the wrong readings. Stage 4 names a mistake at the student's own rate; the images
// check draws such a student at that rate. Empty when none fits.
struct rate_candidate {
    double rate = 1;
    int wraps_at = 0; // the count the current pose wraps around at; 0: it never wraps
};
std::vector<rate_candidate> candidate_rates(const std::vector<float>& times,
                                            const std::vector<pose_blend>& answers, int pose_count,
                                            float tolerance);

// "1 pose per time unit", "2.5 poses per time unit", in the report's language
std::string describe_rate(double rate);

// ---- Asking the student -----------------------------------------------------------------------

// The student's answers, or why there are none (the child's problem, a malformed reply).
struct easing_answers {
    task_reply reply;
    std::vector<float> parameters, values;
    std::string malformed; // non-empty when the reply could not be read
};
easing_answers ask_easing(const grading_context& context);
// The request of the ease task for `parameters`: the same bytes for the student and the reference.
std::string easing_request(const std::vector<float>& parameters);

struct rate_answers {
    task_reply reply;
    std::vector<float> times;
    int pose_count = 0;
    std::vector<pose_blend> blends;
    std::string malformed;
};
rate_answers ask_rate(const grading_context& context, int pose_count);
// choose_poses at the given times.
rate_answers ask_choose(const grading_context& context, int pose_count, const std::vector<float>& times);

} // namespace grader
