// The golden data of public mode (grader/golden): what is written is read back the same, and a
// file that is damaged, cut short, of another format version or made for other questions is
// refused with a message that names the file and what is wrong, never half read.

#include "core/config.hpp"
#include "golden/golden_file.hpp"
#include "golden/golden_source.hpp"
#include "submission/submission.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace grader;

const fs::path model_dir = fs::path(SKINNING_SOURCE_DIR) / "assets/human";

struct GoldenData : testing::Test {
    fs::path dir = fs::temp_directory_path() / ("skinning-golden-test-" + std::to_string(::getpid()));
    fs::path file = dir / "public.golden";
    golden_data data;
    void SetUp() override {
        fs::create_directories(dir);
        data.about = golden_about(grader_config{}, model_summary{"assets/human", 51, 6, 23006}, model_dir);
        data.answers[{task::ease, std::string("\x01\x00\x00\x00\x00\x00\x00\x3f", 8)}] =
            std::string("\x00\x00\x00\x3f", 4);
        data.answers[{task::compose, "question"}] = std::string(100000, 'x');
        write_golden(file, data);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string bytes() const { return test_support::read_file(file); }
    void overwrite(const std::string& b) const { std::ofstream(file, std::ios::binary) << b; }
    static std::string refusal(const fs::path& f) {
        try {
            read_golden(f);
        } catch (const grader_error& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(GoldenData, IsReadBackAsWritten) {
    const golden_data back = read_golden(file);
    EXPECT_EQ(back.about, data.about);
    EXPECT_EQ(back.answers, data.answers);
    // Written again, the same bytes: the kit's golden data is reproducible.
    const std::string first = bytes();
    write_golden(file, back);
    EXPECT_EQ(bytes(), first);
}

TEST_F(GoldenData, AnsweredAndUnansweredQuestions) {
    const golden_source source(std::make_shared<golden_data>(read_golden(file)), file.string());
    const task_reply reply = source.run(task::compose, "question");
    EXPECT_TRUE(reply.ok);
    EXPECT_EQ(reply.payload.size(), 100000u);
    EXPECT_THROW(source.run(task::compose, "another question"), grader_error);
}

TEST_F(GoldenData, AChangedByteBreaksTheChecksum) {
    std::string b = bytes();
    b[b.size() / 2] ^= 1;
    overwrite(b);
    EXPECT_NE(refusal(file).find("checksum does not match"), std::string::npos) << refusal(file);
}

TEST_F(GoldenData, CutShortIsRefused) {
    const std::string whole = bytes();
    for (std::size_t keep :
         {std::size_t{0}, std::size_t{5}, std::size_t{20}, whole.size() / 2, whole.size() - 1}) {
        overwrite(whole.substr(0, keep));
        EXPECT_FALSE(refusal(file).empty()) << keep << " bytes kept";
        EXPECT_NE(refusal(file).find(file.string()), std::string::npos) << refusal(file);
    }
}

TEST_F(GoldenData, AnotherFormatVersionIsNamed) {
    std::string b = bytes();
    b[8] = 9; // the version follows the 8-byte magic
    overwrite(b);
    EXPECT_NE(refusal(file).find("format version 9"), std::string::npos) << refusal(file);
}

TEST_F(GoldenData, NotGoldenDataAtAll) {
    overwrite("{\"times\": [1]}");
    EXPECT_NE(refusal(file).find("not golden data"), std::string::npos) << refusal(file);
    EXPECT_NE(refusal(dir / "missing.golden").find("not found"), std::string::npos);
}

TEST_F(GoldenData, OtherQuestionsOrAnotherModelAreRefusedByName) {
    const model_summary human{"assets/human", 51, 6, 23006};
    EXPECT_NO_THROW(check_golden_fits(data, "g", grader_config{}, human, model_dir));
    grader_config other_times;
    other_times.times = {0.5f};
    try {
        check_golden_fits(data, "g", other_times, human, model_dir);
        ADD_FAILURE() << "other times were accepted";
    } catch (const grader_error& e) {
        EXPECT_NE(std::string(e.what()).find("times"), std::string::npos) << e.what();
    }
    grader_config other_points; // points, tolerances and limits may change
    other_points.points["stage1"] = 50;
    other_points.tolerance.bone_matrix = 1e-3f;
    EXPECT_NO_THROW(check_golden_fits(data, "g", other_points, human, model_dir));
    const fs::path second = fs::path(SKINNING_SOURCE_DIR) / "assets/short_human";
    EXPECT_THROW(check_golden_fits(data, "g", grader_config{},
                                   model_summary{"assets/short_human", 55, 8, 10222}, second),
                 grader_error);
}

} // namespace
