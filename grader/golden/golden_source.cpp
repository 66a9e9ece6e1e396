#include "golden/golden_source.hpp"

#include "base/fingerprint.hpp"
#include "messages/translate.hpp"
#include "submission/submission.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

namespace grader {
namespace {

using json = nlohmann::json;

json questions(const grader_config& config) {
    return {
        {"times", config.times}, {"image_times", config.image_times}, {"random_poses", config.random_poses},
        {"seed", config.seed},   {"image_width", config.image_width}, {"image_height", config.image_height}};
}

json model_json(const model_summary& model, const std::filesystem::path& model_dir) {
    return {{"bones", model.bones},
            {"poses", model.poses},
            {"vertices", model.vertices},
            {"files", fingerprint().add_folder(model_dir).hex()}};
}

} // namespace

std::string golden_about(const grader_config& config, const model_summary& model,
                         const std::filesystem::path& model_dir) {
    const json about{{"format", golden_format_version},
                     {"model", model_json(model, model_dir)},
                     {"questions", questions(config)}};
    return about.dump(1);
}

void check_golden_fits(const golden_data& data, const std::string& file, const grader_config& config,
                       const model_summary& model, const std::filesystem::path& model_dir) {
    json about;
    try {
        about = json::parse(data.about);
    } catch (const json::exception&) {
        throw grader_error(tr("{0}: its description is not JSON", {file}));
    }
    if (about.value("model", json()) != model_json(model, model_dir))
        throw grader_error(
            tr("{0}: made for another model than {1}: public mode grades on the kit's own model only",
               {file, model.text()}));
    const json want = questions(config), made = about.value("questions", json::object());
    for (const auto& [key, value] : want.items())
        if (made.value(key, json()) != value)
            throw grader_error(
                tr("{0}: made with {1} = {2}, but the config asks {3}: in public mode the config may "
                   "change points, tolerances and limits, not the questions",
                   {file, key, made.value(key, json()).dump(), value.dump()}));
}

golden_source::golden_source(std::shared_ptr<const golden_data> data, std::string file)
    : data_(std::move(data)), file_(std::move(file)) {}

task_reply golden_source::run(task t, const std::string& request) const {
    const auto at = data_->answers.find({t, request});
    if (at == data_->answers.end())
        throw grader_error(
            tr("{0}: holds no answer of the reference to a question of task {1} (the grader asks "
               "what the golden data was not made for)",
               {file_, std::to_string(static_cast<unsigned>(t))}));
    task_reply reply;
    reply.ok = true;
    reply.status = reply_status::ok;
    reply.payload = at->second;
    return reply;
}

task_reply recording_source::run(task t, const std::string& request) const {
    task_reply reply = inner_.run(t, request);
    if (reply.ok) {
        const std::lock_guard lock(mutex_);
        data_.answers.insert_or_assign({t, request}, reply.payload);
    }
    return reply;
}

golden_data recording_source::recorded(std::string about) const {
    const std::lock_guard lock(mutex_);
    golden_data copy = data_;
    copy.about = std::move(about);
    return copy;
}

} // namespace grader
