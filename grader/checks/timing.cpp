#include "checks/timing.hpp"

#include "checks/compare.hpp"
#include "checks/mistake_models.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace grader {
namespace {

// Neighbouring samples are 0.001 apart: a correct easing steeper than 50 times linear there would
// be a jump to the eye anyway (the steepest known in-out easings reach 5 to 7 times linear).
constexpr float largest_step = 0.05f;
// The slope over the first and last hundredth of [0, 1]; "slows" when clearly below linear (1).
constexpr std::size_t slope_span = 10;
constexpr double slow_slope = 0.9;

// The known easings' names, in the mistake models' order (grader/instructor_only/easing_ways.cpp).
// The name is the slides' term (smoothstep, ...), the same in every language.
const std::vector<const char*>& known_easing_names() {
    static const std::vector<const char*> names{
        "smoothstep 3t^2 - 2t^3", "smootherstep 6t^5 - 15t^4 + 10t^3", "sine in-out (1 - cos(pi t)) / 2",
        "quadratic in-out", "cubic in-out", "quartic in-out", "quintic in-out", "circular in-out",
        // Easings that slow at one end only: named so that the half marks say which one it is.
        "quadratic ease-in t^2", "cubic ease-in t^3", "quadratic ease-out 1 - (1 - t)^2",
        "cubic ease-out 1 - (1 - t)^3", "sine ease-in 1 - cos(pi t / 2)", "sine ease-out sin(pi t / 2)"};
    return names;
}

std::string sample(float t, float value) {
    return "ease(" + number(t) + ") = " + number(value);
}

} // namespace

std::vector<float> easing_parameters(const grader_config& config) {
    std::vector<float> parameters;
    // The hidden checks sample between the public samples (the ends stay: they are the properties).
    const float shift =
        config.hidden_inputs ? 0.1f + 0.8f * static_cast<float>(config.seed % 1000) / 1000.f : 0.f;
    for (std::size_t i = 0; i < dense_easing_samples; ++i) {
        const bool end = i == 0 || i + 1 == dense_easing_samples;
        parameters.push_back((static_cast<float>(i) + (end ? 0.f : shift)) /
                             static_cast<float>(dense_easing_samples - 1));
    }
    for (float time : config.times) parameters.push_back(time - std::floor(time));
    return parameters;
}

easing_analysis analyse_easing(const std::vector<float>& parameters, const std::vector<float>& values,
                               float tolerance, const known_easings& known) {
    easing_analysis a;
    const std::size_t n = dense_easing_samples;
    a.identity = true;
    for (std::size_t i = 0; i < values.size(); ++i)
        a.identity &= std::abs(values[i] - parameters[i]) <= tolerance;
    if (a.identity) return a;

    const auto bad = std::find_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); });
    if (bad != values.end()) {
        const std::size_t i = static_cast<std::size_t>(bad - values.begin());
        a.faults.push_back({tr("not a number: ease must give a finite value for every t in [0, 1]"),
                            tr("first at {0}", {sample(parameters[i], values[i])})});
        return a; // every other property would only repeat it
    }
    if (std::abs(values[0]) > tolerance || std::abs(values[n - 1] - 1.f) > tolerance)
        a.faults.push_back(
            {tr("the ends are not kept: ease(0) must be 0 and ease(1) must be 1, so that each pose is "
                "reached"),
             sample(0, values[0]) + ", " + sample(1, values[n - 1])});
    for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] < -tolerance || values[i] > 1.f + tolerance) {
            a.faults.push_back({tr("leaves [0, 1]: the figure would overshoot a pose"),
                                tr("first at {0}", {sample(parameters[i], values[i])})});
            break;
        }
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (values[i + 1] < values[i] - tolerance) {
            a.faults.push_back(
                {tr("goes backwards: ease must not decrease, or the figure moves back towards the pose it "
                    "left"),
                 tr("first from {0} to {1}",
                    {sample(parameters[i], values[i]), sample(parameters[i + 1], values[i + 1])})});
            break;
        }
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (std::abs(values[i + 1] - values[i]) > largest_step) {
            a.faults.push_back({tr("jumps: ease must be continuous, or the figure jumps between two frames"),
                                tr("first from {0} to {1}", {sample(parameters[i], values[i]),
                                                             sample(parameters[i + 1], values[i + 1])})});
            break;
        }
    // Over the parameters asked (the hidden checks' lie between the public ones).
    a.start_slope =
        (values[slope_span] - values[0]) / (static_cast<double>(parameters[slope_span]) - parameters[0]);
    a.end_slope = (values[n - 1] - values[n - 1 - slope_span]) /
                  (static_cast<double>(parameters[n - 1]) - parameters[n - 1 - slope_span]);
    a.slows_at_start = a.start_slope < slow_slope;
    a.slows_at_end = a.end_slope < slow_slope;

    a.known = known_easing_of(known, parameters, values, 10 * tolerance);
    return a;
}

known_easings ask_known_easings(const task_source& models, const std::vector<float>& parameters) {
    const task_reply reply = models.run(easing_ways, easing_request(parameters));
    if (!reply.ok) throw grader_error(tr("the grader's mistake models failed: {0}", {reply.problem}));
    wire_reader in(reply.payload);
    if (in.u32() != known_easing_names().size() || in.u32() != parameters.size())
        throw wire_error("wrong counts in the mistake models' reply");
    known_easings known{parameters, std::vector<std::vector<double>>(known_easing_names().size())};
    for (std::vector<double>& values : known.values)
        for (std::size_t i = 0; i < parameters.size(); ++i) {
            const std::uint64_t low = in.u32(), high = in.u32();
            values.push_back(std::bit_cast<double>(low | high << 32));
        }
    in.expect_end();
    return known;
}

std::string known_easing_of(const known_easings& known, const std::vector<float>& parameters,
                            const std::vector<float>& values, float tolerance) {
    // Where each parameter is among the known ones (the same list, most often).
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i < known.parameters.size() && known.parameters[i] == parameters[i]) {
            at.push_back(i);
            continue;
        }
        const auto found = std::find(known.parameters.begin(), known.parameters.end(), parameters[i]);
        if (found == known.parameters.end()) return {}; // not asked: no name
        at.push_back(static_cast<std::size_t>(found - known.parameters.begin()));
    }
    for (std::size_t k = 0; k < known.values.size(); ++k) {
        bool same = true;
        for (std::size_t i = 0; i < values.size() && same; ++i)
            same = std::abs(values[i] - known.values[k][at[i]]) <= tolerance;
        if (same) return known_easing_names()[k];
    }
    return {};
}

std::vector<float> rate_times(const grader_config& config, int pose_count) {
    // Small times first: at 0.01 even a rate of hundreds of poses per unit has not wrapped yet.
    // Large ones make a pose count written into the code show at any rate.
    std::vector<float> times{0.01f, 0.03f, 0.1f, 0.2f, 0.3f,   0.45f, 0.7f,
                             0.9f,  1.7f,  2.2f, 3.3f, 37.45f, 91.3f};
    times.push_back(static_cast<float>(pose_count) - 0.4f);
    times.push_back(static_cast<float>(pose_count) + 0.2f);
    times.insert(times.end(), config.times.begin(), config.times.end());
    return times;
}

pose_blend blend_at(double rate, float time, int pose_count) {
    const double u = rate * static_cast<double>(time), whole = std::floor(u);
    pose_blend b;
    b.current = static_cast<int>(std::fmod(whole, static_cast<double>(pose_count)));
    b.next = (b.current + 1) % pose_count;
    b.t = static_cast<float>(u - whole);
    return b;
}

pose_blend expected_blend(double rate, float time, int pose_count, const pose_blend& got, float tolerance) {
    pose_blend want = blend_at(rate, time, pose_count);
    const float near = parameter_tolerance(rate, time, tolerance);
    // The side is the one got's t took, whatever its pose (which may be wrong on either side).
    if (want.t >= 1.f - near && got.t <= near)
        want.current = (want.current + 1) % pose_count, want.t = std::max(0.f, want.t - 1.f);
    else if (want.t <= near && got.t >= 1.f - near)
        want.current = (want.current + pose_count - 1) % pose_count, want.t = std::min(1.f, want.t + 1.f);
    want.next = (want.current + 1) % pose_count;
    return want;
}

float parameter_tolerance(double rate, float time, float tolerance) {
    // A float product of size x is off by up to half its unit in the last place, x * 2^-24; the
    // fraction taken from it inherits that error.
    // In double, capped: rate * time may be beyond what a float holds.
    const double product = std::min(rate * std::abs(static_cast<double>(time)), 1e30);
    return tolerance + static_cast<float>(4.0 * product * std::numeric_limits<float>::epsilon());
}

namespace {

// Distance from an answer's position in the cycle (current + t) to the expected one, around the
// cycle: current 5 with t 0.9999 is as good as current 0 with t 0.0001.
double cycle_distance(double position, double rate, float time, double cycle) {
    const double expected = std::fmod(rate * static_cast<double>(time), cycle);
    const double d = std::fmod(std::abs(position - expected), cycle);
    return std::min(d, cycle - d);
}

bool plausible(const pose_blend& b, int pose_count, float tolerance) {
    return b.current >= 0 && b.current < pose_count && std::isfinite(b.t) && b.t >= -tolerance &&
           b.t <= 1.f + tolerance;
}

// A rate within float noise of a simple fraction (2, 0.5, 1.5, 10) is that fraction.
double snapped(double rate) {
    for (int q = 1; q <= 12; ++q) {
        const double p = std::round(rate * q);
        if (p >= 1 && std::abs(rate - p / q) <= 2e-5 * rate) return p / q;
    }
    return rate;
}

// The rate at which `positions` (one per time) grow with the time, wrapping around every `cycle`
// (infinity: never), when one rate fits every position within float noise.
std::optional<double> fit_rate(const std::vector<float>& times, const std::vector<double>& positions,
                               double cycle, float tolerance) {
    std::vector<std::size_t> order(times.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
    // The first time that has moved gives a rough rate; each later time refines it, counting the
    // whole cycles the earlier estimate says have passed.
    double rate = 0;
    for (std::size_t i : order) {
        const double time = times[i], seen = positions[i];
        if (time <= 0) continue;
        if (rate == 0) {
            if (seen > 0) rate = seen / time;
            continue;
        }
        const double predicted = rate * time;
        const double cycles = std::isinf(cycle) ? 0 : std::round((predicted - seen) / cycle);
        const double unwrapped = std::isinf(cycle) ? seen : seen + cycles * cycle; // not 0 * infinity
        if (cycles < 0 || std::abs(unwrapped - predicted) > 0.25) break;
        rate = unwrapped / time;
    }
    if (!(rate > 0) || !std::isfinite(rate)) return std::nullopt;
    // A simple fraction first (it is what most rates are); else the rate as measured, for a
    // student's 0.33333f or 1.6667f.
    for (const double candidate : {snapped(rate), rate}) {
        bool fits = true;
        for (std::size_t i : order)
            fits = fits && cycle_distance(positions[i], candidate, times[i], cycle) <=
                               parameter_tolerance(candidate, times[i], tolerance);
        if (fits) return candidate;
    }
    return std::nullopt;
}

// Where each answer is in the cycle, read the right way: current + t.
std::vector<double> positions_of(const std::vector<pose_blend>& answers) {
    std::vector<double> positions;
    for (const pose_blend& b : answers) positions.push_back(b.current + static_cast<double>(b.t));
    return positions;
}

// The rate at which the current poses alone change (floor(rate * time) mod pose_count), whatever
// t says: each answer bounds the rate to an interval, once the cycles passed are plain; the
// simplest fraction within the last interval, if it gives every current pose.
std::optional<double> current_rate(const std::vector<float>& times, const std::vector<pose_blend>& answers,
                                   int pose_count) {
    std::vector<std::size_t> order(times.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
    double low = 0, high = std::numeric_limits<double>::infinity();
    for (std::size_t i : order) {
        const double time = times[i], c = answers[i].current;
        if (time <= 0 || c < 0 || c >= pose_count) continue;
        // rate * time lies in [c + j * pose_count, c + j * pose_count + 1) for one whole j.
        const double j_low = std::ceil((low * time - c - 1) / pose_count);
        const double j_high = std::isinf(high) ? j_low : std::floor((high * time - c) / pose_count);
        if (j_low != j_high && !std::isinf(high)) continue; // which cycle is not plain yet
        const double j = std::max(0.0, j_low);
        low = std::max(low, (c + j * pose_count) / time);
        high = std::min(high, (c + j * pose_count + 1) / time);
        if (!(low < high)) return std::nullopt;
    }
    if (std::isinf(high) || !(high > 0)) return std::nullopt;
    double rate = (low + high) / 2;
    for (int q = 1; q <= 12; ++q) { // the simplest fraction within the interval
        const double p = std::ceil(low * q);
        if (p >= 1 && p / q < high) {
            rate = p / q;
            break;
        }
    }
    for (std::size_t i = 0; i < times.size(); ++i)
        if (blend_at(rate, times[i], pose_count).current != answers[i].current) return std::nullopt;
    return rate;
}

} // namespace

pose_rate find_pose_rate(const std::vector<float>& times, const std::vector<pose_blend>& answers,
                         int pose_count, float tolerance) {
    for (const pose_blend& b : answers)
        if (!plausible(b, pose_count, tolerance)) return {};
    const std::optional<double> rate = fit_rate(times, positions_of(answers), pose_count, tolerance);
    if (!rate) return {};
    return {true, *rate};
}

std::vector<rate_candidate> candidate_rates(const std::vector<float>& times,
                                            const std::vector<pose_blend>& answers, int pose_count,
                                            float tolerance) {
    constexpr double never = std::numeric_limits<double>::infinity();
    std::vector<rate_candidate> found;
    const auto add = [&](std::optional<double> rate, int wraps_at) {
        if (!rate) return;
        for (const rate_candidate& c : found)
            if (c.rate == *rate && c.wraps_at == wraps_at) return;
        found.push_back({*rate, wraps_at});
    };
    if (answers.empty()) return found;
    for (const pose_blend& b : answers)
        if (b.current < 0 || !std::isfinite(b.t)) return found;
    const int highest = std::max_element(answers.begin(), answers.end(), [](const auto& a, const auto& b) {
                            return a.current < b.current;
                        })->current;
    // Read the right way, at the model's count (t may leave [0, 1) here: a rounded time), at a
    // count written into the code (2 and up: a single pose is "always pose 0"), and never wrapping.
    const std::vector<double> right = positions_of(answers);
    if (highest < pose_count) add(fit_rate(times, right, pose_count, tolerance), pose_count);
    for (int m = std::max(2, highest + 1); m <= 64; ++m)
        if (m != pose_count) add(fit_rate(times, right, m, tolerance), m);
    add(fit_rate(times, right, never, tolerance), 0);
    // t reversed (current + 1 - t), and t the time itself.
    std::vector<double> reversed, t_alone;
    for (const pose_blend& b : answers) {
        reversed.push_back(b.current + 1 - static_cast<double>(b.t));
        t_alone.push_back(b.t);
    }
    if (highest < pose_count) add(fit_rate(times, reversed, pose_count, tolerance), pose_count);
    add(fit_rate(times, t_alone, never, tolerance), 0);
    // The current pose alone, for a t that does not go with it.
    add(current_rate(times, answers, pose_count), pose_count);
    return found;
}

std::string describe_rate(double rate) {
    // A whole rate is counted ("1 pose", "2 poses"); a fraction takes the form of its own ("2.5 poses").
    if (rate >= 1 && rate < 1e6 && rate == std::floor(rate))
        return plural(static_cast<long long>(rate), "{0} pose per time unit|{0} poses per time unit");
    return tr("{0} poses per time unit", {number(static_cast<float>(rate), 6)});
}

std::string easing_request(const std::vector<float>& parameters) {
    fw::byte_writer request;
    request.u32(static_cast<std::uint32_t>(parameters.size()));
    for (float t : parameters) request.f32(t);
    return request.data();
}

easing_answers ask_easing(const grading_context& context) {
    easing_answers a;
    a.parameters = easing_parameters(context.config);
    a.reply = context.student.run(task::ease, easing_request(a.parameters));
    if (!a.reply.ok) return a;
    try {
        wire_reader in(a.reply.payload);
        for (std::size_t i = 0; i < a.parameters.size(); ++i) a.values.push_back(in.f32());
        in.expect_end();
    } catch (const wire_error& e) {
        a.malformed = tr("sent a malformed reply: {0}", {e.what()});
    }
    return a;
}

rate_answers ask_rate(const grading_context& context, int pose_count) {
    return ask_choose(context, pose_count, rate_times(context.config, pose_count));
}

rate_answers ask_choose(const grading_context& context, int pose_count, const std::vector<float>& times) {
    rate_answers a;
    a.times = times;
    a.pose_count = pose_count;
    fw::byte_writer request;
    request.i32(pose_count);
    request.u32(static_cast<std::uint32_t>(a.times.size()));
    for (float t : a.times) request.f32(t);
    a.reply = context.student.run(task::choose, request.data());
    if (!a.reply.ok) return a;
    try {
        wire_reader in(a.reply.payload);
        a.blends.resize(a.times.size());
        for (pose_blend& b : a.blends) b.current = in.i32(), b.next = in.i32(), b.t = in.f32();
        in.expect_end();
    } catch (const wire_error& e) {
        a.malformed = tr("sent a malformed reply: {0}", {e.what()});
    }
    return a;
}

} // namespace grader
