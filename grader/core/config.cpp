#include "core/config.hpp"

#include "submission/submission.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace grader {
namespace {

using json = nlohmann::json;

template <class T> constexpr bool is_vector = false;
template <class T> constexpr bool is_vector<std::vector<T>> = true;

// Whether `v` holds a number of type T exactly. nlohmann_json's get<T>() would also take true for
// 1, cut 2.5 to 2 and wrap -1 to 4294967295, and a number beyond an int's range is undefined
// behaviour.
template <class T> bool holds(const json& v) {
    if constexpr (std::is_integral_v<T>) {
        if (v.is_number_unsigned()) return std::in_range<T>(v.get<std::uint64_t>());
        return v.is_number_integer() && std::in_range<T>(v.get<std::int64_t>());
    } else {
        static_assert(std::is_floating_point_v<T>);
        return v.is_number() && std::abs(v.get<double>()) <= std::numeric_limits<T>::max();
    }
}

// What holds<T> accepts, for the message.
template <class T> std::string expected() {
    if constexpr (std::is_integral_v<T>) {
        return "an integer within " + std::to_string(std::numeric_limits<T>::min()) + ".." +
               std::to_string(std::numeric_limits<T>::max());
    } else if constexpr (std::is_same_v<T, float>) {
        return "a number within float's range";
    } else {
        return "a number";
    }
}

// A wrong value for a message: a scalar as written, an array or an object by its kind only (it may
// be nested deep enough for the recursive dump() to overflow the stack).
std::string shown(const json& v) {
    return v.is_structured() ? std::string(v.type_name()) : v.dump();
}

// Reads the JSON fields a section knows, and says which key was wrong, and where.
class section {
  public:
    section(const json& object, std::string where) : object_(object), where_(std::move(where)) {
        if (!object_.is_object()) throw grader_error(where_ + ": expected an object");
    }

    // A number, or an array of numbers (each named by its index when wrong).
    template <class T> void read(const char* key, T& value) {
        known_.push_back(key);
        if (!object_.contains(key)) return;
        const json& v = object_.at(key);
        const std::string where = where_ + "." + key;
        if constexpr (is_vector<T>) {
            using element = typename T::value_type;
            if (!v.is_array())
                throw grader_error(where + ": wrong type (" + shown(v) + "), expected an array of numbers");
            for (std::size_t i = 0; i < v.size(); ++i)
                if (!holds<element>(v[i]))
                    throw grader_error(where + "[" + std::to_string(i) + "]: wrong type (" + shown(v[i]) +
                                       "), expected " + expected<element>());
        } else if (!holds<T>(v)) {
            throw grader_error(where + ": wrong type (" + shown(v) + "), expected " + expected<T>());
        }
        value = v.get<T>();
    }

    // A size in units of 2^shift bytes (MiB: 20, KiB: 10): a whole number whose bytes fit a size_t.
    void read_size(const char* key, std::size_t& bytes, int shift) {
        std::uint64_t units = bytes >> shift;
        read(key, units);
        if (units > (std::numeric_limits<std::size_t>::max() >> shift))
            throw grader_error(where_ + "." + key + ": " + std::to_string(units) + " is too large, at most " +
                               std::to_string(std::numeric_limits<std::size_t>::max() >> shift));
        bytes = static_cast<std::size_t>(units) << shift;
    }

    section sub(const char* key) {
        known_.push_back(key);
        static const json empty = json::object(); // a missing section: the defaults stay
        return section(object_.contains(key) ? object_.at(key) : empty, where_ + "." + key);
    }

    bool has(const char* key) const { return object_.contains(key); }

    // Any key not read is a typo or a setting this version does not have.
    void finish() const {
        for (const auto& [key, value] : object_.items())
            if (std::find(known_.begin(), known_.end(), key) == known_.end())
                throw grader_error(where_ + ": unknown key '" + key + "'");
    }

  private:
    const json& object_; // never a copy: copying a deeply nested value overflows the stack
    std::string where_;
    std::vector<std::string> known_;
};

void read_limits(section s, process_limits& l) {
    s.read("wall_seconds", l.wall_seconds);
    s.read("cpu_seconds", l.cpu_seconds);
    s.read_size("memory_mib", l.memory_bytes, 20);
    s.read("processes", l.processes);
    s.read_size("file_mib", l.file_bytes, 20);
    s.read_size("output_kib", l.output_bytes, 10);
    s.finish();
}

} // namespace

grader_config load_config(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw grader_error(file.string() + ": cannot open the config");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return parse_config(text, file.string());
}

grader_config parse_config(std::string_view text, const std::string& name) {
    json document;
    try {
        document = json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throw grader_error(name + ": not valid JSON: " + e.what());
    } catch (const json::out_of_range& e) { // a number beyond a double, such as 1e400
        throw grader_error(name + ": a number out of range: " + e.what());
    }
    grader_config c;
    section root(document, name);
    section points = root.sub("points");
    for (auto& [id, value] : c.points) points.read(id.c_str(), value);
    points.finish();
    root.read("times", c.times);
    root.read("image_times", c.image_times);
    root.read("random_poses", c.random_poses);
    root.read("seed", c.seed);
    root.read("image_width", c.image_width);
    root.read("image_height", c.image_height);
    section t = root.sub("tolerances");
    t.read("bone_matrix", c.tolerance.bone_matrix);
    t.read("uniform_value", c.tolerance.uniform_value);
    t.read("vertex_position", c.tolerance.vertex_position);
    t.read("vertex_normal", c.tolerance.vertex_normal);
    t.read("parameter", c.tolerance.parameter);
    t.read("interpolated", c.tolerance.interpolated);
    t.read("easing", c.tolerance.easing);
    t.read("image_channel", c.tolerance.image_channel);
    t.read("image_neighbourhood", c.tolerance.image_neighbourhood);
    t.read("image_failing_fraction", c.tolerance.image_failing_fraction);
    t.finish();
    read_limits(root.sub("stage_limits"), c.stage_limits);
    read_limits(root.sub("compile_limits"), c.compile_limits);
    root.finish();
    if (c.image_width < 16 || c.image_height < 16 || c.image_width > 4096 || c.image_height > 4096)
        throw grader_error(name + ": image_width and image_height must be within 16..4096");
    if (c.random_poses < 0 || c.random_poses > 1000)
        throw grader_error(name + ": random_poses within 0..1000");
    return c;
}

} // namespace grader
