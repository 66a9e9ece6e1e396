#include "core/config.hpp"

#include "messages/translate.hpp"
#include "submission/submission.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <type_traits>

namespace grader {
namespace {

using json = nlohmann::json;

// A value as the message shows it: on one line (dump escapes newlines), and not too long; an array
// or an object by its kind only (it may be nested deep enough for the recursive dump() to
// overflow the stack).
std::string shown(const json& value) {
    if (value.is_structured()) return value.type_name();
    std::string text = value.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return text;
}

std::string number_text(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", x);
    return text;
}

// A number within [min, max], and whole for an integer type. `where` is "file: key". A `max` as
// large as a float's is no bound of the setting, only of the type.
template <class T> T number(const json& value, const std::string& where, double min, double max) {
    if (!value.is_number()) throw grader_error(tr("{0}: expected a number, got {1}", {where, shown(value)}));
    // A count is written as one (192, not 192.0 or 1.92e2): what is read is what the file says.
    if (std::is_integral_v<T> && !value.is_number_integer())
        throw grader_error(tr("{0}: expected a whole number, got {1}", {where, shown(value)}));
    const double x = value.get<double>();
    if (x >= min && x <= max) return static_cast<T>(x);
    std::string range = tr("must be within {0}..{1}", {number_text(min), number_text(max)});
    if (max >= std::numeric_limits<float>::max()) // no bound of the setting's own, only its type's
        range = x > max    ? tr("too large")
                : min == 0 ? tr("must not be negative")
                           : tr("must be at least {0}", {number_text(min)});
    throw grader_error(tr("{0}: {1}, got {2}", {where, range, shown(value)}));
}

// The keys of one object of the config: reads those it knows, checks their types and ranges, and
// says which key was wrong, and in which file.
class section {
  public:
    section(const json& object, std::string file, std::string path)
        : object_(object), file_(std::move(file)), path_(std::move(path)) {
        if (!object_.is_object())
            throw grader_error(tr("{0}: expected an object, got {1}", {place(), shown(object_)}));
    }

    // T is a number type; the bounds default to what T holds (a float beyond FLT_MAX would
    // become infinite).
    template <class T>
    void read(const char* key, T& value, double min = static_cast<double>(std::numeric_limits<T>::lowest()),
              double max = static_cast<double>(std::numeric_limits<T>::max())) {
        known_.push_back(key);
        if (object_.contains(key)) value = number<T>(object_.at(key), where(key), min, max);
    }

    void read_flag(const char* key, bool& value) {
        known_.push_back(key);
        if (!object_.contains(key)) return;
        if (!object_.at(key).is_boolean())
            throw grader_error(
                tr("{0}: expected true or false, got {1}", {where(key), shown(object_.at(key))}));
        value = object_.at(key).get<bool>();
    }

    // A list of at least one number: an empty one would let its check pass without asking anything.
    void read_list(const char* key, std::vector<float>& values, double min, double max) {
        known_.push_back(key);
        if (!object_.contains(key)) return;
        const json& list = object_.at(key);
        if (!list.is_array() || list.empty())
            throw grader_error(tr("{0}: expected a list of numbers, got {1}", {where(key), shown(list)}));
        values.clear();
        for (std::size_t k = 0; k < list.size(); ++k)
            values.push_back(number<float>(list[k], where(key) + "[" + std::to_string(k) + "]", min, max));
    }

    // A list of folder names (strings), possibly empty.
    void read_paths(const char* key, std::vector<std::filesystem::path>& values) {
        known_.push_back(key);
        if (!object_.contains(key)) return;
        const json& list = object_.at(key);
        if (!list.is_array())
            throw grader_error(
                tr("{0}: expected a list of folder names, got {1}", {where(key), shown(list)}));
        values.clear();
        for (std::size_t k = 0; k < list.size(); ++k) {
            if (!list[k].is_string() || list[k].get<std::string>().empty())
                throw grader_error(tr("{0}: expected a folder name, got {1}",
                                      {where(key) + "[" + std::to_string(k) + "]", shown(list[k])}));
            values.emplace_back(list[k].get<std::string>());
        }
    }

    section sub(const char* key) {
        known_.push_back(key);
        static const json empty = json::object(); // a missing section: the defaults stay
        return section(object_.contains(key) ? object_.at(key) : empty, file_,
                       path_.empty() ? key : path_ + "." + key);
    }

    // Any key not read is a typo or a setting this version does not have.
    void finish() const {
        for (const auto& [key, value] : object_.items())
            if (std::find(known_.begin(), known_.end(), key) == known_.end())
                throw grader_error(tr("{0}: unknown key '{1}'", {place(), key}));
    }

  private:
    // "file: path", or the file alone for the top of the document.
    std::string place() const { return file_ + (path_.empty() ? "" : ": " + path_); }

    std::string where(const std::string& key) const {
        return file_ + ": " + (path_.empty() ? "" : path_ + ".") + key;
    }

    const json& object_; // never a copy: copying a deeply nested value overflows the stack
    std::string file_, path_;
    std::vector<std::string> known_;
};

void read_limits(section s, process_limits& l) {
    constexpr double most_mib = 1 << 24; // 16 TiB: beyond it, a shift by 20 would overflow
    std::size_t memory_mib = l.memory_bytes >> 20, file_mib = l.file_bytes >> 20,
                output_kib = l.output_bytes >> 10, output_total_mib = l.output_total_bytes >> 20;
    s.read("wall_seconds", l.wall_seconds, 0.001, 1e6);
    s.read("cpu_seconds", l.cpu_seconds, 1, 1e6);
    s.read("memory_mib", memory_mib, 0, most_mib); // 0: no limit
    s.read("processes", l.processes, 1);
    s.read("file_mib", file_mib, 1, most_mib);
    s.read("output_kib", output_kib, 0, most_mib);
    s.read("output_total_mib", output_total_mib, 1, most_mib);
    s.finish();
    l.memory_bytes = memory_mib << 20;
    l.file_bytes = file_mib << 20;
    l.output_bytes = output_kib << 10;
    l.output_total_bytes = output_total_mib << 20;
}

// Where the parser is in the document, as the key of the config ("times[1]", "tolerances.easing"):
// for the one error that nlohmann::json reports without a position, a number too large for a
// double (1e999, the only way to write an infinity in JSON).
class parse_position {
  public:
    bool follow(json::parse_event_t event, const json& parsed) {
        using e = json::parse_event_t;
        if (event == e::object_start || event == e::array_start || event == e::value)
            if (!levels_.empty() && levels_.back().array) ++levels_.back().count;
        if (event == e::object_start || event == e::array_start)
            levels_.push_back({event == e::array_start, {}, 0});
        if (event == e::key) levels_.back().key = parsed.get<std::string>();
        if (event == e::object_end || event == e::array_end) levels_.pop_back();
        return true;
    }

    // The value being read when the parser stopped: one past the last element of a list.
    std::string key() const {
        std::string text;
        for (std::size_t k = 0; k < levels_.size(); ++k) {
            const level& l = levels_[k];
            if (l.array)
                text += "[" + std::to_string(k + 1 == levels_.size() ? l.count : l.count - 1) + "]";
            else
                text += (text.empty() ? "" : ".") + l.key;
        }
        return text;
    }

  private:
    struct level {
        bool array;
        std::string key;
        std::size_t count = 0;
    };
    std::vector<level> levels_;
};

// nlohmann::json's message without its "[json.exception.parse_error.101] " prefix.
std::string without_id(const char* what) {
    const char* end = std::strstr(what, "] ");
    return what[0] == '[' && end ? end + 2 : what;
}

std::string read_file(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code error;
    if (std::filesystem::is_directory(file, error))
        throw grader_error(tr("{0}: a folder, not a config file", {name}));
    std::ifstream in(file, std::ios::binary);
    if (!in) throw grader_error(tr("{0}: cannot open the config: {1}", {name, std::strerror(errno)}));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw grader_error(tr("{0}: cannot read the config: {1}", {name, std::strerror(errno)}));
    return text.str();
}

json parse_document(std::string_view text, const std::string& name) {
    parse_position position;
    try {
        return json::parse(
            text,
            [&](int, json::parse_event_t event, json& parsed) { return position.follow(event, parsed); },
            /*allow_exceptions=*/true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throw grader_error(tr("{0}: not valid JSON: {1}", {name, without_id(e.what())}));
    } catch (const json::exception& e) {
        const std::string key = position.key();
        throw grader_error(name + ": " + (key.empty() ? "" : key + ": ") + without_id(e.what()));
    }
}

} // namespace

grader_config load_config(const std::filesystem::path& file, const grader_config& base) {
    return parse_config(read_file(file), file.string(), base);
}

grader_config parse_config(std::string_view text, const std::string& name, const grader_config& base) {
    const json document = parse_document(text, name);
    grader_config c = base;
    section root(document, name, "");
    section points = root.sub("points");
    for (auto& [id, value] : c.points) points.read(id.c_str(), value, 0, 1e6);
    points.finish();
    section bonus = root.sub("bonus");
    for (auto& [id, value] : c.bonus) bonus.read(id.c_str(), value, 0, 1e6);
    bonus.finish();
    // Animation time starts at 0; a negative time is nothing the practice asks a student about.
    root.read_list("times", c.times, 0, std::numeric_limits<float>::max());
    root.read_list("image_times", c.image_times, 0, std::numeric_limits<float>::max());
    root.read("random_poses", c.random_poses, 0, 1000);
    root.read("seed", c.seed);
    root.read("image_width", c.image_width, 16, 4096);
    root.read("image_height", c.image_height, 16, 4096);
    section t = root.sub("tolerances");
    for (auto [key, value] : {std::pair{"bone_matrix", &c.tolerance.bone_matrix},
                              {"uniform_value", &c.tolerance.uniform_value},
                              {"vertex_position", &c.tolerance.vertex_position},
                              {"vertex_normal", &c.tolerance.vertex_normal},
                              {"parameter", &c.tolerance.parameter},
                              {"interpolated", &c.tolerance.interpolated},
                              {"easing", &c.tolerance.easing}})
        t.read(key, *value, 0);
    t.read("image_channel", c.tolerance.image_channel, 0, 1);
    t.read("image_neighbourhood", c.tolerance.image_neighbourhood, 0, 64);
    t.read("image_failing_fraction", c.tolerance.image_failing_fraction, 0, 1);
    t.finish();
    read_limits(root.sub("stage_limits"), c.stage_limits);
    read_limits(root.sub("compile_limits"), c.compile_limits);
    section box = root.sub("sandbox");
    box.read_flag("bubblewrap", c.sandbox.bubblewrap);
    box.read("first_user_id", c.sandbox.first_user_id, 1000, 4e9); // not a system user
    box.finish();
    section hidden = root.sub("hidden");
    hidden.read_flag("enabled", c.hidden.enabled);
    hidden.read_list("times", c.hidden.times, 0, std::numeric_limits<float>::max());
    hidden.read_list("image_times", c.hidden.image_times, 0, std::numeric_limits<float>::max());
    hidden.read("random_poses", c.hidden.random_poses, 1, 1000);
    hidden.read("seed", c.hidden.seed);
    hidden.read_paths("models", c.hidden.models);
    section hidden_points = hidden.sub("points");
    for (auto& [id, value] : c.hidden.points) hidden_points.read(id.c_str(), value, 0, 1e6);
    hidden_points.finish();
    section hidden_bonus = hidden.sub("bonus");
    for (auto& [id, value] : c.hidden.bonus) hidden_bonus.read(id.c_str(), value, 0, 1e6);
    hidden_bonus.finish();
    hidden.read_flag("details", c.hidden.details);
    hidden.finish();
    if (c.hidden.enabled && (c.hidden.times.empty() || c.hidden.image_times.empty()))
        throw grader_error(tr("{0}: hidden: enabled needs times and image_times of its own", {name}));
    root.finish();
    return c;
}

} // namespace grader
