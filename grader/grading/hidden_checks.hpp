#pragma once
// The instructor's hidden checks: each check graded again with inputs the student kit's golden
// data does not hold (set times, random poses and transforms from another seed) and on other
// models, and summed up as one hidden check per public one. A submission that writes the public
// answers into its code passes the public checks and fails these, and the diagnosis says so.

#include "core/config.hpp"
#include "core/report.hpp"
#include "model/model.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// The config of the hidden gradings: the hidden times, seed and points instead of the public ones.
grader_config hidden_grading_config(const grader_config& config);

// A folder of hidden.models: relative ones are in the project.
std::filesystem::path hidden_model_dir(const std::filesystem::path& given,
                                       const std::filesystem::path& project);
// Throws grader_error naming the config key and the loader's message.
model load_hidden_model(const std::filesystem::path& dir, const std::filesystem::path& given);

struct hidden_run {
    std::string where; // "with other inputs (seed 7207)", "on assets/short_human (55 bones, …)"
    std::vector<check_result> checks; // in the order of the public checks
};

// The hidden check that goes with `public_result` (the index-th check of every run): its points
// the average share earned over the runs, its diagnosis the first run's that fell short.
check_result combine_hidden(const check_result& public_result, const std::vector<hidden_run>& runs,
                            std::size_t index, const grader_config& config);

hidden_summary hidden_summary_of(const grader_config& config, bool public_mode);

} // namespace grader
