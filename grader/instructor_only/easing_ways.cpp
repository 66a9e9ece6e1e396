// The known easings stage 5 names (and stage 4, where interpolate blends at an easing's weight), in
// the order of their names in checks/timing.cpp.

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

#include <bit>
#include <cmath>
#include <functional>
#include <numbers>

namespace grader {
namespace {

constexpr double pi = std::numbers::pi;

double in_out(double t, double power) {
    return t < 0.5 ? std::pow(2 * t, power) / 2 : 1 - std::pow(2 - 2 * t, power) / 2;
}

const std::vector<std::function<double(double)>>& easing_functions() {
    static const std::vector<std::function<double(double)>> list{
        [](double t) { return t * t * (3 - 2 * t); },
        [](double t) { return t * t * t * (t * (6 * t - 15) + 10); },
        [](double t) { return (1 - std::cos(pi * t)) / 2; },
        [](double t) { return in_out(t, 2); },
        [](double t) { return in_out(t, 3); },
        [](double t) { return in_out(t, 4); },
        [](double t) { return in_out(t, 5); },
        [](double t) {
            return t < 0.5 ? (1 - std::sqrt(1 - 4 * t * t)) / 2
                           : (std::sqrt(1 - std::pow(2 - 2 * t, 2)) + 1) / 2;
        },
        [](double t) { return t * t; },
        [](double t) { return t * t * t; },
        [](double t) { return 1 - (1 - t) * (1 - t); },
        [](double t) { return 1 - std::pow(1 - t, 3); },
        [](double t) { return 1 - std::cos(pi * t / 2); },
        [](double t) { return std::sin(pi * t / 2); },
    };
    return list;
}

} // namespace

// The count of easings and of parameters, then each easing's values (doubles, as two u32, low
// first) at each parameter.
std::string easing_ways_reply(const std::string& request) {
    wire_reader in(request);
    std::vector<float> parameters(in.u32());
    for (float& t : parameters) t = in.f32();
    in.expect_end();
    fw::byte_writer out;
    out.u32(static_cast<std::uint32_t>(easing_functions().size()));
    out.u32(static_cast<std::uint32_t>(parameters.size()));
    for (const auto& f : easing_functions())
        for (float t : parameters) {
            const auto bits = std::bit_cast<std::uint64_t>(f(t));
            out.u32(static_cast<std::uint32_t>(bits)), out.u32(static_cast<std::uint32_t>(bits >> 32));
        }
    return out.data();
}

} // namespace grader
