// The grader's config: the documented defaults file says what the code does, and a wrong key or
// value is named, never ignored.

#include "core/config.hpp"
#include "submission/submission.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

fs::path write_config(const std::string& name, const std::string& text) {
    const fs::path file = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".json");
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

TEST(GraderConfig, NamesAnUnknownKey) {
    EXPECT_NE(error_of(R"({"tolerances": {"bone_matrx": 1}})").find("tolerances: unknown key 'bone_matrx'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"point": {}})").find("unknown key 'point'"), std::string::npos);
}

TEST(GraderConfig, NamesAWrongType) {
    EXPECT_NE(error_of(R"({"seed": "many"})").find(".seed: wrong type"), std::string::npos);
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
    EXPECT_NE(message.find(": a number out of range: "), std::string::npos) << message;
    EXPECT_NE(message.find("1e400"), std::string::npos) << message;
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
        EXPECT_STREQ(e.what(), "in memory: image_width and image_height must be within 16..4096");
    }
}

} // namespace
