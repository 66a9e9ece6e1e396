#include "checks/context.hpp"

#include "messages/translate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace grader {
namespace {

// A small generator of our own: std::uniform_*_distribution differ between standard libraries,
// and the grader must ask the same questions everywhere.
struct lcg {
    std::uint32_t state;
    float uniform() { // [0, 1)
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    }
    float between(float lo, float hi) { return lo + (hi - lo) * uniform(); }
};

bone_pose random_bone_pose(lcg& random) {
    const glm::vec3 axis =
        glm::normalize(glm::vec3(random.between(-1, 1), random.between(-1, 1), random.between(0.1f, 1)));
    bone_pose p;
    p.rotation = glm::angleAxis(random.between(-1.2f, 1.2f), axis);
    p.scale = random.uniform() < 0.3f ? random.between(0.8f, 1.25f) : 1.f;
    p.translation = {random.between(-0.1f, 0.1f), random.between(-0.1f, 0.1f), random.between(-0.1f, 0.1f)};
    return p;
}

} // namespace

std::vector<bone_pose> random_transforms(std::uint32_t seed, int count) {
    lcg random{seed ^ 0x9e3779b9u}; // not the random poses' sequence
    std::vector<bone_pose> transforms(static_cast<std::size_t>(count));
    for (bone_pose& b : transforms) b = random_bone_pose(random);
    return transforms;
}

std::vector<pose> test_poses(const grading_context& context) {
    std::vector<pose> poses = context.human.poses;
    lcg random{context.config.seed};
    for (int k = 0; k < context.config.random_poses; ++k) {
        pose p(context.human.bones.size());
        for (bone_pose& b : p) b = random_bone_pose(random);
        poses.push_back(p);
    }
    return poses;
}

std::string test_pose_name(const grading_context& context, std::size_t k) {
    const std::size_t model_poses = context.human.poses.size();
    return k < model_poses ? "poses[" + std::to_string(k) + "]"
                           : tr("random pose {0}", {std::to_string(k - model_poses + 1)});
}

std::vector<worst_case> worst_cases(std::vector<worst_case> all, double tolerance, std::size_t count) {
    const auto larger = [](double e) { return std::isnan(e) ? std::numeric_limits<double>::infinity() : e; };
    std::erase_if(all, [&](const worst_case& w) { return larger(w.error) <= tolerance; });
    std::stable_sort(all.begin(), all.end(), [&](const worst_case& a, const worst_case& b) {
        return larger(a.error) > larger(b.error);
    });
    if (all.size() > count) all.resize(count);
    return all;
}

check_result start_check(const grading_context& context, const char* id, const std::string& title) {
    check_result r;
    r.id = id;
    r.title = title;
    const auto points = context.config.points.find(id);
    r.max_points = points == context.config.points.end() ? 0.0 : points->second;
    return r;
}

check_result& errored(check_result& result, const task_reply& reply) {
    return errored(result, reply, reply.problem);
}

check_result& errored(check_result& result, const task_reply& reply, const std::string& problem) {
    const fault blame = reply.ok ? fault::grader : reply.blame;
    if (blame == fault::student) {
        result.outcome = verdict::fail;
        result.points = 0;
        result.diagnosis = problem;
    } else {
        could_not_run(result, blame == fault::machine ? error_cause::machine : error_cause::grader, problem);
    }
    // The first lines of what the code printed, if anything: often the best clue to a crash.
    if (!reply.output.empty()) result.details.push_back(tr("it printed: {0}", {reply.output.substr(0, 300)}));
    return result;
}

check_result& could_not_run(check_result& result, error_cause cause, const std::string& problem) {
    result.outcome = verdict::error;
    result.cause = cause;
    result.points = 0;
    result.diagnosis = tr("the grader could not run this check: {0}", {problem});
    return result;
}

std::vector<std::string> log_lines(const std::string& log, std::size_t max, const std::string& containing) {
    std::vector<std::string> lines;
    std::istringstream in(log);
    for (std::string line; lines.size() < max && std::getline(in, line);)
        if (!line.empty() && line.find(containing) != std::string::npos) lines.push_back(line);
    return lines;
}

check_result& passed(check_result& result) {
    result.outcome = verdict::pass;
    result.points = result.max_points;
    return result;
}

check_result& failed(check_result& result, verdict outcome, std::string diagnosis,
                     std::vector<std::string> details) {
    result.outcome = outcome;
    result.points = 0;
    result.diagnosis = std::move(diagnosis);
    result.details = std::move(details);
    return result;
}

} // namespace grader
