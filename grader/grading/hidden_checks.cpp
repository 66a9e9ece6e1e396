#include "grading/hidden_checks.hpp"

#include "messages/translate.hpp"
#include "model/load_model.hpp"
#include "submission/submission.hpp"

namespace grader {

grader_config hidden_grading_config(const grader_config& config) {
    grader_config hidden = config;
    hidden.times = config.hidden.times;
    hidden.image_times = config.hidden.image_times;
    hidden.random_poses = config.hidden.random_poses;
    hidden.seed = config.hidden.seed;
    hidden.points = config.hidden.points;
    hidden.hidden.enabled = false;
    hidden.hidden_inputs = true;
    return hidden;
}

std::filesystem::path hidden_model_dir(const std::filesystem::path& given,
                                       const std::filesystem::path& project) {
    return given.is_absolute() ? given : project / given;
}

model load_hidden_model(const std::filesystem::path& dir, const std::filesystem::path& given) {
    try {
        return fw::load_model(dir);
    } catch (const std::exception& e) {
        throw grader_error("hidden.models: " + given.string() + ": " + e.what());
    }
}

namespace {

double share(const check_result& c) {
    if (c.max_points > 0) return c.points / c.max_points;
    return c.outcome == verdict::pass ? 1.0 : 0.0;
}

} // namespace

check_result combine_hidden(const check_result& public_result, const std::vector<hidden_run>& runs,
                            std::size_t index, const grader_config& config) {
    check_result r;
    r.id = public_result.id + ".hidden";
    r.title = tr("{0} (hidden)", {public_result.title});
    r.hidden = true;
    r.bonus = public_result.bonus;
    const std::map<std::string, double>& table = r.bonus ? config.hidden.bonus : config.hidden.points;
    const auto points = table.find(public_result.id);
    r.max_points = points == table.end() ? 0.0 : points->second;
    double earned = 0;
    const hidden_run* first_short = nullptr;
    for (const hidden_run& run : runs) {
        const check_result& c = run.checks.at(index);
        earned += share(c);
        if (!first_short && c.outcome != verdict::pass) first_short = &run;
    }
    r.points = runs.empty() ? 0.0 : r.max_points * earned / static_cast<double>(runs.size());
    if (!first_short) {
        r.outcome = verdict::pass;
        r.points = r.max_points;
        return r;
    }
    const check_result& c = first_short->checks.at(index);
    r.outcome = c.outcome;
    r.cause = c.cause;
    // Right where the kit could check, wrong elsewhere: the answers may be written into the code.
    const bool public_only = public_result.outcome == verdict::pass;
    const std::string diagnosis = first_short->where + ", " + c.diagnosis;
    r.diagnosis = public_only
                      ? tr("the results hold only for the public inputs (are answers written into the "
                           "code?): {0}",
                           {diagnosis})
                      : diagnosis;
    r.details = c.details;
    return r;
}

hidden_summary hidden_summary_of(const grader_config& config, bool public_mode) {
    hidden_summary h;
    h.graded = config.hidden.enabled && !public_mode;
    if (!h.graded) return h;
    h.seed = config.hidden.seed;
    h.random_poses = config.hidden.random_poses;
    h.times = config.hidden.times;
    h.image_times = config.hidden.image_times;
    for (const auto& m : config.hidden.models) h.models.push_back(m.string());
    h.details = config.hidden.details;
    return h;
}

} // namespace grader
