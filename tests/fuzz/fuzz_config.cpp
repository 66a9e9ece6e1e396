// libFuzzer target: grader::parse_config (the grader's config: JSON with comments) on arbitrary
// text. A refusal must be a grader::grader_error naming the file. What loads must be within the
// documented ranges and hold the file's own numbers: a number that does not fit its setting (a
// negative seed, a fraction of a pixel, true for a count, a float beyond float's range) must be
// refused as a wrong type, never changed on the way in.

#include "core/config.hpp"
#include "fuzz_check.hpp"
#include "submission/submission.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <utility>

namespace {

using json = nlohmann::json;

// The value of `key` in `object`, or null when absent (the default stays).
const json* find(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

// An integer setting holds exactly the file's integer.
template <class T> void same_integer(const json* v, T loaded) {
    if (v == nullptr) return;
    FUZZ_CHECK(v->is_number_integer());
    if (v->is_number_unsigned())
        FUZZ_CHECK(std::cmp_equal(v->get<std::uint64_t>(), loaded));
    else
        FUZZ_CHECK(std::cmp_equal(v->get<std::int64_t>(), loaded));
}

// A size in units of 2^shift bytes (memory_mib, file_mib, output_kib): a whole number, exactly.
void same_size(const json* v, std::size_t loaded_bytes, int shift) {
    if (v == nullptr) return;
    same_integer(v, loaded_bytes >> shift);
    FUZZ_CHECK((loaded_bytes >> shift) << shift == loaded_bytes);
}

void same_double(const json* v, double loaded) {
    if (v == nullptr) return;
    FUZZ_CHECK(v->is_number());
    FUZZ_CHECK(v->get<double>() == loaded);
}

// A float setting: a number of the file, within float's range (no infinite tolerance).
void same_float(const json* v, float loaded) {
    if (v == nullptr) return;
    FUZZ_CHECK(v->is_number());
    FUZZ_CHECK(std::isfinite(loaded));
    if (v->is_number_float()) FUZZ_CHECK(loaded == static_cast<float>(v->get<double>()));
}

void same_floats(const json* v, const std::vector<float>& loaded) {
    if (v == nullptr) return;
    FUZZ_CHECK(v->is_array() && v->size() == loaded.size());
    for (std::size_t i = 0; i < loaded.size(); ++i) same_float(&(*v)[i], loaded[i]);
}

void same_limits(const json* v, const grader::process_limits& l) {
    if (v == nullptr) return;
    same_double(find(*v, "wall_seconds"), l.wall_seconds);
    same_integer(find(*v, "cpu_seconds"), l.cpu_seconds);
    same_size(find(*v, "memory_mib"), l.memory_bytes, 20);
    same_integer(find(*v, "processes"), l.processes);
    same_size(find(*v, "file_mib"), l.file_bytes, 20);
    same_size(find(*v, "output_kib"), l.output_bytes, 10);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::bytes(data, size);
    const std::string name = "config.json";
    grader::grader_config c;
    try {
        c = grader::parse_config(text, name);
    } catch (const grader::grader_error& e) {
        FUZZ_CHECK(fuzz::names_file(e.what(), name));
        return 0;
    }

    FUZZ_CHECK(c.image_width >= 16 && c.image_width <= 4096);
    FUZZ_CHECK(c.image_height >= 16 && c.image_height <= 4096);
    FUZZ_CHECK(c.random_poses >= 0 && c.random_poses <= 1000);
    FUZZ_CHECK(c.points.size() == 6);

    // The same text read by nlohmann_json alone: the config holds the file's values.
    const json document = json::parse(text, nullptr, true, /*ignore_comments=*/true);
    FUZZ_CHECK(document.is_object());
    if (const json* points = find(document, "points"))
        for (const auto& [id, value] : c.points) same_double(find(*points, id.c_str()), value);
    same_floats(find(document, "times"), c.times);
    same_floats(find(document, "image_times"), c.image_times);
    same_integer(find(document, "random_poses"), c.random_poses);
    same_integer(find(document, "seed"), c.seed);
    same_integer(find(document, "image_width"), c.image_width);
    same_integer(find(document, "image_height"), c.image_height);
    if (const json* t = find(document, "tolerances")) {
        const grader::tolerances& l = c.tolerance;
        same_float(find(*t, "bone_matrix"), l.bone_matrix);
        same_float(find(*t, "uniform_value"), l.uniform_value);
        same_float(find(*t, "vertex_position"), l.vertex_position);
        same_float(find(*t, "vertex_normal"), l.vertex_normal);
        same_float(find(*t, "parameter"), l.parameter);
        same_float(find(*t, "interpolated"), l.interpolated);
        same_float(find(*t, "easing"), l.easing);
        same_float(find(*t, "image_channel"), l.image_channel);
        same_integer(find(*t, "image_neighbourhood"), l.image_neighbourhood);
        same_float(find(*t, "image_failing_fraction"), l.image_failing_fraction);
    }
    same_limits(find(document, "stage_limits"), c.stage_limits);
    same_limits(find(document, "compile_limits"), c.compile_limits);
    return 0;
}
