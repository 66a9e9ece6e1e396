// The grader's reading of the two choices stages 4 and 5 leave open (grader/checks/timing.hpp):
// which functions count as an easing, and which choose_poses answers fit a constant pose rate.

#include "checks/mistake_models.hpp"
#include "checks/timing.hpp"
#include "core/config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace {

using grader::easing_analysis;

constexpr float tolerance = 1e-4f;
constexpr float pi = std::numbers::pi_v<float>;

// The known easings from the instructor's mistake models, as the grader asks them.
grader::known_easings known_at(const std::vector<float>& parameters) {
    struct no_reference : grader::task_source {
        grader::task_reply run(grader::task, const std::string&) const override { return {}; }
    };
    const no_reference none;
    const model no_model;
    return grader::ask_known_easings(*grader::with_mistake_models(none, no_model), parameters);
}

easing_analysis analyse(const std::function<float(float)>& ease) {
    const std::vector<float> parameters = grader::easing_parameters(grader::grader_config{});
    std::vector<float> values;
    for (float t : parameters) values.push_back(ease(t));
    return grader::analyse_easing(parameters, values, tolerance, known_at(parameters));
}

struct easing_case {
    const char* name;
    std::function<float(float)> ease;
    bool valid, slows_at_start, slows_at_end;
    const char* known; // the name the grader gives it, or "" for none
    const char* fault; // a word of the first fault's diagnosis, or "" for none
};

const std::vector<easing_case>& easing_cases() {
    static const std::vector<easing_case> list{
        {"smoothstep", [](float t) { return t * t * (3 - 2 * t); }, true, true, true, "smoothstep", ""},
        {"smootherstep", [](float t) { return t * t * t * (t * (6 * t - 15) + 10); }, true, true, true,
         "smootherstep", ""},
        {"sine", [](float t) { return 0.5f - 0.5f * std::cos(pi * t); }, true, true, true, "sine in-out", ""},
        {"cubic_in_out", [](float t) { return t < 0.5f ? 4 * t * t * t : 1 - std::pow(2 - 2 * t, 3.f) / 2; },
         true, true, true, "cubic in-out", ""},
        {"own_blend", [](float t) { return 0.5f * t + 0.5f * t * t * (3 - 2 * t); }, true, true, true, "",
         ""},
        {"ease_in_t2", [](float t) { return t * t; }, false, true, false, "quadratic ease-in", ""},
        {"ease_out", [](float t) { return 1 - (1 - t) * (1 - t); }, false, false, true, "quadratic ease-out",
         ""},
        {"wiggle", [](float t) { return t + 0.05f * std::sin(2 * pi * t); }, false, false, false, "", ""},
        {"ends_not_kept", [](float t) { return 3 * t * t - t * t * t; }, false, true, false, "", "ends"},
        {"backwards", [](float t) { return t * t * (3 - 2 * t) + 0.06f * std::sin(6 * pi * t); }, false,
         false, false, "", "backwards"},
        {"step", [](float t) { return t < 0.5f ? 0.f : 1.f; }, false, true, true, "", "jumps"},
        {"overshoot", [](float t) { return t * t * (3 - 2 * t) + 0.2f * std::sin(pi * t); }, false, false,
         false, "", "leaves"},
        {"nan", [](float t) { return std::sqrt(t - 0.5f); }, false, false, false, "", "not a number"},
    };
    return list;
}

class Easing : public testing::TestWithParam<easing_case> {};

TEST_P(Easing, IsGradedOnTheProperties) {
    const easing_case& c = GetParam();
    const easing_analysis a = analyse(c.ease);
    EXPECT_FALSE(a.identity);
    EXPECT_EQ(a.valid(), c.valid);
    if (!*c.fault) {
        EXPECT_TRUE(a.faults.empty()) << a.faults.front().diagnosis;
        EXPECT_EQ(a.slows_at_start, c.slows_at_start) << a.start_slope;
        EXPECT_EQ(a.slows_at_end, c.slows_at_end) << a.end_slope;
    } else {
        ASSERT_FALSE(a.faults.empty());
        EXPECT_NE(a.faults.front().diagnosis.find(c.fault), std::string::npos) << a.faults.front().diagnosis;
        EXPECT_NE(a.faults.front().detail.find("ease("), std::string::npos) << "names the first sample";
    }
    if (*c.known)
        EXPECT_EQ(a.known.rfind(c.known, 0), 0u) << a.known;
    else
        EXPECT_EQ(a.known, "");
}

INSTANTIATE_TEST_SUITE_P(Functions, Easing, testing::ValuesIn(easing_cases()),
                         [](const testing::TestParamInfo<easing_case>& info) { return info.param.name; });

TEST(Easing, TheIdentityIsNoEasingYet) {
    EXPECT_TRUE(analyse([](float t) { return t; }).identity);
}

// choose_poses answers at the grader's times as a float program at `rate` would give them.
std::vector<pose_blend> answers_at(double rate, int pose_count, const std::vector<float>& times) {
    std::vector<pose_blend> result;
    for (float time : times) {
        const float u = time * static_cast<float>(rate), whole = std::floor(u);
        pose_blend b;
        b.current = static_cast<int>(std::fmod(whole, static_cast<float>(pose_count)));
        b.next = (b.current + 1) % pose_count;
        b.t = u - whole;
        result.push_back(b);
    }
    return result;
}

TEST(PoseRate, AnyConstantRateIsFoundAndNamed) {
    const std::vector<float> times = grader::rate_times(grader::grader_config{}, 6);
    for (double rate : {1.0, 2.0, 0.5, 2.5, 10.0, 24.0, 1.5}) {
        const grader::pose_rate r = grader::find_pose_rate(times, answers_at(rate, 6, times), 6, tolerance);
        EXPECT_TRUE(r.constant) << rate;
        EXPECT_EQ(r.rate, rate);
    }
    EXPECT_EQ(grader::describe_rate(1), "1 pose per time unit");
    EXPECT_EQ(grader::describe_rate(2.5), "2.5 poses per time unit");
}

TEST(PoseRate, AMappingThatIsNotAConstantRateIsNot) {
    const std::vector<float> times = grader::rate_times(grader::grader_config{}, 6);
    std::vector<pose_blend> squared = answers_at(1, 6, times);
    for (std::size_t i = 0; i < times.size(); ++i) {
        const float u = times[i] * times[i];
        squared[i] = {static_cast<int>(std::fmod(std::floor(u), 6.f)), 0, u - std::floor(u)};
    }
    EXPECT_FALSE(grader::find_pose_rate(times, squared, 6, tolerance).constant);
    std::vector<pose_blend> reversed = answers_at(1, 6, times);
    for (pose_blend& b : reversed) b.t = 1 - b.t;
    EXPECT_FALSE(grader::find_pose_rate(times, reversed, 6, tolerance).constant);
    std::vector<pose_blend> unwrapped = answers_at(1, 1000000, times);
    EXPECT_FALSE(grader::find_pose_rate(times, unwrapped, 6, tolerance).constant);
}

// Issue 19: students of the 2021 course wrote `% 6` (its model had six poses) at rates of their own.
TEST(PoseRate, ACountWrittenIntoTheCodeIsFoundTogetherWithAnyRate) {
    const std::vector<float> times = grader::rate_times(grader::grader_config{}, 9);
    for (double rate : {1.0, 2.0, 0.5, 2.5, 10.0}) {
        const std::vector<pose_blend> answers = answers_at(rate, 6, times);
        EXPECT_FALSE(grader::find_pose_rate(times, answers, 9, tolerance).constant) << rate;
        const std::vector<grader::rate_candidate> found =
            grader::candidate_rates(times, answers, 9, tolerance);
        ASSERT_FALSE(found.empty()) << rate;
        EXPECT_EQ(found.front().rate, rate);
        EXPECT_EQ(found.front().wraps_at, 6) << rate;
    }
    // The right count is a valid rate, first.
    const std::vector<grader::rate_candidate> right =
        grader::candidate_rates(times, answers_at(10, 9, times), 9, tolerance);
    ASSERT_FALSE(right.empty());
    EXPECT_EQ(right.front().rate, 10);
    EXPECT_EQ(right.front().wraps_at, 9);
}

TEST(PoseRate, AMistakenReadingIsFoundAtItsRate) {
    const std::vector<float> times = grader::rate_times(grader::grader_config{}, 6);
    const auto has = [](const std::vector<grader::rate_candidate>& found, double rate, int wraps_at) {
        return std::any_of(found.begin(), found.end(),
                           [&](const auto& c) { return c.rate == rate && c.wraps_at == wraps_at; });
    };
    std::vector<pose_blend> reversed = answers_at(2, 6, times);
    for (pose_blend& b : reversed) b.t = 1 - b.t;
    EXPECT_TRUE(has(grader::candidate_rates(times, reversed, 6, tolerance), 2, 6));
    // The current pose never wrapped, at 10 poses per time unit.
    EXPECT_TRUE(has(grader::candidate_rates(times, answers_at(10, 1000000, times), 6, tolerance), 10, 0));
    // t the (scaled) time itself.
    std::vector<pose_blend> time_itself = answers_at(2.5, 6, times);
    for (std::size_t i = 0; i < times.size(); ++i) time_itself[i].t = times[i] * 2.5f;
    EXPECT_TRUE(has(grader::candidate_rates(times, time_itself, 6, tolerance), 2.5, 0));
    // No reading makes a squared time a constant rate.
    std::vector<pose_blend> squared = answers_at(1, 6, times);
    for (std::size_t i = 0; i < times.size(); ++i) {
        const float u = times[i] * times[i];
        squared[i] = {static_cast<int>(std::fmod(std::floor(u), 6.f)), 0, u - std::floor(u)};
    }
    EXPECT_TRUE(grader::candidate_rates(times, squared, 6, tolerance).empty());
}

TEST(PoseRate, AWholeNumberWithinFloatNoiseMayFallOnEitherSide) {
    // 0.7f * 10 is 7 in float, 6.99999988 in double: current 1, t 0 is as right as current 0, t ~1.
    const pose_blend got{1, 2, 0.f};
    const pose_blend want = grader::expected_blend(10, 0.7f, 6, got, tolerance);
    EXPECT_EQ(want.current, 1);
    EXPECT_EQ(want.next, 2);
    EXPECT_NEAR(want.t, 0.f, 1e-6f);
}

} // namespace
