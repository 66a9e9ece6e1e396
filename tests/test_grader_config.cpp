// The grader's config: the documented defaults file says what the code does, and a wrong key or
// value is named, never ignored.

#include "core/config.hpp"
#include "submission/submission.hpp"

#include "support/files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

// In a folder of this test's own, removed when it ends.
fs::path write_config(const std::string& name, const std::string& text) {
    static const test_support::temp_folder dir("skinning-config");
    const fs::path file = dir.path / (name + "-" + std::to_string(::getpid()) + ".json");
    std::ofstream(file) << text;
    return file;
}

std::string error_of(const std::string& text) {
    try {
        grader::load_config(write_config("bad", text));
    } catch (const grader::grader_error& e) {
        return e.what();
    }
    return "no error";
}

TEST(GraderConfig, DefaultFileMatchesTheBuiltInDefaults) {
    const grader::grader_config file =
        grader::load_config(fs::path(SKINNING_SOURCE_DIR) / "grader/config/default.json");
    const grader::grader_config built_in;
    EXPECT_EQ(file.points, built_in.points);
    EXPECT_EQ(file.times, built_in.times);
    EXPECT_EQ(file.image_times, built_in.image_times);
    EXPECT_EQ(file.random_poses, built_in.random_poses);
    EXPECT_EQ(file.seed, built_in.seed);
    EXPECT_EQ(file.image_width, built_in.image_width);
    EXPECT_FLOAT_EQ(file.tolerance.bone_matrix, built_in.tolerance.bone_matrix);
    EXPECT_FLOAT_EQ(file.tolerance.vertex_normal, built_in.tolerance.vertex_normal);
    EXPECT_FLOAT_EQ(file.tolerance.image_failing_fraction, built_in.tolerance.image_failing_fraction);
    EXPECT_EQ(file.tolerance.image_neighbourhood, built_in.tolerance.image_neighbourhood);
    EXPECT_EQ(file.stage_limits.memory_bytes, built_in.stage_limits.memory_bytes);
    EXPECT_EQ(file.stage_limits.wall_seconds, built_in.stage_limits.wall_seconds);
    EXPECT_EQ(file.compile_limits.memory_bytes, built_in.compile_limits.memory_bytes);
    EXPECT_EQ(file.compile_limits.output_bytes, built_in.compile_limits.output_bytes);
}

TEST(GraderConfig, OverridesOnlyWhatItNames) {
    const auto c = grader::load_config(write_config("partial", R"({"points": {"stage3": 40}, "seed": 7})"));
    EXPECT_EQ(c.points.at("stage3"), 40);
    EXPECT_EQ(c.points.at("stage1"), 20);
    EXPECT_EQ(c.seed, 7u);
}

// The instructor's hidden checks: none built in (the student kit must not hold their inputs), all
// in grader/config/hidden.json, which a config file then changes key by key.
TEST(GraderConfig, HiddenChecksComeFromTheirOwnFile) {
    EXPECT_FALSE(grader::grader_config{}.hidden.enabled);
    EXPECT_TRUE(grader::grader_config{}.hidden.times.empty());
    const grader::grader_config hidden =
        grader::load_config(fs::path(SKINNING_SOURCE_DIR) / "grader/config/hidden.json");
    EXPECT_TRUE(hidden.hidden.enabled);
    EXPECT_FALSE(hidden.hidden.times.empty());
    EXPECT_FALSE(hidden.hidden.image_times.empty());
    EXPECT_NE(hidden.hidden.seed, grader::grader_config{}.seed);
    ASSERT_EQ(hidden.hidden.models.size(), 1u);
    EXPECT_EQ(hidden.hidden.models[0], "assets/short_human");
    // The public settings are the defaults'.
    EXPECT_EQ(hidden.times, grader::grader_config{}.times);
    const auto over = grader::load_config(
        write_config("over-hidden", R"({"hidden": {"seed": 5, "details": false}})"), hidden);
    EXPECT_EQ(over.hidden.seed, 5u);
    EXPECT_FALSE(over.hidden.details);
    EXPECT_EQ(over.hidden.times, hidden.hidden.times);
    EXPECT_NE(error_of(R"({"hidden": {"seeds": 1}})").find("hidden: unknown key 'seeds'"), std::string::npos);
    EXPECT_NE(error_of(R"({"hidden": {"models": [""]}})").find("hidden.models[0]: expected a folder name"),
              std::string::npos);
    EXPECT_NE(
        error_of(R"({"hidden": {"enabled": true}})").find("hidden: enabled needs times and image_times"),
        std::string::npos);
}

TEST(GraderConfig, NamesAnUnknownKey) {
    EXPECT_NE(error_of(R"({"tolerances": {"bone_matrx": 1}})").find("tolerances: unknown key 'bone_matrx'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"point": {}})").find("unknown key 'point'"), std::string::npos);
}

TEST(GraderConfig, NamesAWrongType) {
    EXPECT_NE(error_of(R"({"seed": "many"})").find(": seed: expected a number, got \"many\""),
              std::string::npos);
    EXPECT_NE(error_of(R"({"times": [1, "x"]})").find(": times[1]: expected a number"), std::string::npos);
    EXPECT_NE(error_of(R"({"times": 1})").find(": times: expected a list of numbers"), std::string::npos);
    // With no times the images check would pass without rendering anything.
    EXPECT_NE(error_of(R"({"image_times": []})").find(": image_times: expected a list of numbers, got array"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"random_poses": 2.5})").find(": random_poses: expected a whole number"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"tolerances": []})").find(": tolerances: expected an object"), std::string::npos);
}

TEST(GraderConfig, NamesAValueOutOfRange) {
    EXPECT_NE(error_of(R"({"times": [0, -0.5]})").find(": times[1]: must not be negative, got -0.5"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"image_times": [1e300]})").find(": image_times[0]: too large"), std::string::npos);
    // JSON has no infinity; a number too large for a double is the nearest thing.
    EXPECT_NE(error_of(R"({"times": [1, 1e999]})").find(": times[1]: number overflow parsing '1e999'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"tolerances": {"easing": 1e999}})").find(": tolerances.easing: number overflow"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"tolerances": {"easing": -1}})").find(": tolerances.easing: must not be negative"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"seed": -1})").find(": seed: must be within 0..4294967295"), std::string::npos);
    EXPECT_NE(error_of(R"({"stage_limits": {"wall_seconds": 0}})")
                  .find(": stage_limits.wall_seconds: must be within"),
              std::string::npos);
}

TEST(GraderConfig, RejectsBrokenJsonAndBadSizes) {
    EXPECT_NE(error_of("{ not json").find("not valid JSON"), std::string::npos);
    EXPECT_NE(error_of(R"({"image_width": 3})").find("16..4096"), std::string::npos);
}

// nlohmann_json refuses a number beyond a double with out_of_range, not parse_error (found by
// tests/fuzz/fuzz_config): it escaped as a message without the file's name.
TEST(GraderConfig, NamesANumberBeyondADouble) {
    const std::string message = error_of(R"({"tolerances": {"bone_matrix": 1e400}})");
    EXPECT_NE(message.find("bad-"), std::string::npos) << message;
    EXPECT_NE(message.find(": tolerances.bone_matrix: number overflow"), std::string::npos) << message;
    EXPECT_NE(message.find("1e400"), std::string::npos) << message;
}

// A number is taken as it is or refused (found by tests/fuzz/fuzz_config): nlohmann_json's get<T>
// took true for 1, cut 2.5 to 2 and wrapped -1 to 4294967295, a number beyond an int's range was
// undefined behaviour (in practice INT_MIN, refused by the wrong check), and so was a negative or
// huge memory_mib, file_mib or output_kib; 0.5 MiB became 0, which is no limit at all.
TEST(GraderConfig, RefusesNumbersThatDoNotFitTheirSetting) {
    const std::pair<const char*, const char*> cases[] = {
        {R"({"random_poses": 1e10})", ": random_poses: expected a whole number, got 10000000000.0"},
        {R"({"random_poses": 4294967297})", ": random_poses: must be within 0..1000, got 4294967297"},
        {R"({"random_poses": true})", ": random_poses: expected a number, got true"},
        {R"({"image_width": 192.5})", ": image_width: expected a whole number, got 192.5"},
        {R"({"image_width": 192.0})", ": image_width: expected a whole number, got 192.0"},
        {R"({"seed": -1})", ": seed: must be within 0..4294967295, got -1"},
        {R"({"tolerances": {"easing": 1e300}})", ": tolerances.easing: too large, got 1e+300"},
        {R"({"tolerances": {"image_neighbourhood": 1.5}})",
         ": tolerances.image_neighbourhood: expected a whole"},
        {R"({"times": [0, 1e39]})", ": times[1]: too large, got 1e+39"},
        {R"({"points": {"stage1": false}})", ": points.stage1: expected a number, got false"},
        {R"({"stage_limits": {"memory_mib": -1}})",
         ": stage_limits.memory_mib: must be within 0..16777216, got -1"},
        {R"({"stage_limits": {"memory_mib": 1e30}})", ": stage_limits.memory_mib: expected a whole number"},
        {R"({"stage_limits": {"output_kib": 0.5}})",
         ": stage_limits.output_kib: expected a whole number, got 0.5"},
        {R"({"compile_limits": {"file_mib": 17592186044416}})",
         ": compile_limits.file_mib: must be within 1..16777216, got 17592186044416"},
        {R"({"compile_limits": {"cpu_seconds": 2147483648}})",
         ": compile_limits.cpu_seconds: must be within 1..1000000"},
    };
    for (const auto& [text, message] : cases)
        EXPECT_NE(error_of(text).find(message), std::string::npos) << text << " -> " << error_of(text);
}

TEST(GraderConfig, TakesNumbersThatFitAsTheyAre) {
    const auto c = grader::parse_config(
        R"({"seed": 4294967295, "times": [0, 1.5], "points": {"stage1": 20.5}, "random_poses": 1000,
            "stage_limits": {"wall_seconds": 2.5, "memory_mib": 0, "output_kib": 3},
            "compile_limits": {"file_mib": 16777216}})",
        "in memory");
    EXPECT_EQ(c.seed, 4294967295u);
    EXPECT_EQ(c.times, (std::vector<float>{0.f, 1.5f}));
    EXPECT_EQ(c.points.at("stage1"), 20.5);
    EXPECT_EQ(c.random_poses, 1000);
    EXPECT_EQ(c.stage_limits.wall_seconds, 2.5);
    EXPECT_EQ(c.stage_limits.memory_bytes, 0u);
    EXPECT_EQ(c.stage_limits.output_bytes, 3u << 10);
    EXPECT_EQ(c.compile_limits.file_bytes, std::size_t{16777216} << 20);
}

// A config of deeply nested brackets is refused, not a stack overflow (found by probing the fuzz
// target with large inputs): each section held a copy of its JSON, and nlohmann_json copies (and
// dumps, for the message) recursively. Its parser and destructor do not recurse.
TEST(GraderConfig, RefusesDeeplyNestedValues) {
    // Deep enough that any recursion over it (a copy, a dump) overflows the stack: a million for the
    // whole document; a quarter of that under each key, where the same code reads it (and a fifth of
    // the time, which the sanitizer build notices).
    const auto nested = [](std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); };
    EXPECT_NE(error_of(nested(1'000'000)).find(": expected an object"), std::string::npos);
    const std::string deep = nested(250'000);
    EXPECT_NE(error_of(R"({"points": )" + deep + "}").find(": points: expected an object"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"times": )" + deep + "}").find(": times[0]: expected a number, got array"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"seed": )" + deep + "}").find(": seed: expected a number, got array"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"unknown": )" + deep + "}").find("unknown key 'unknown'"), std::string::npos);
}

TEST(GraderConfig, InMemoryTextReadsLikeTheFile) {
    const std::string text = "// a comment\n{\"seed\": 7, /* another */ \"points\": {\"images\": 0}}";
    const auto c = grader::parse_config(text, "in memory");
    EXPECT_EQ(c.seed, 7u);
    EXPECT_EQ(c.points.at("images"), 0);
    EXPECT_EQ(c.points.at("stage1"), 20);
    try {
        grader::parse_config(R"({"image_height": 5000})", "in memory");
        ADD_FAILURE() << "no error";
    } catch (const grader::grader_error& e) {
        EXPECT_STREQ(e.what(), "in memory: image_height: must be within 16..4096, got 5000");
    }
}

} // namespace
