// Headless rendering of the committed model through OSMesa, by the real programs: the images show
// a figure inside the frame, the same moment gives the same bytes, different moments differ; stage
// 6's dual quaternions on --skinning dq, and the slides' picture of what they fix.

#include "gl/image_file.hpp"
#include "support/image_checks.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using test_support::quoted;
using test_support::run_program;

class HeadlessRender : public testing::Test {
  protected:
    void SetUp() override {
        dir =
            fs::temp_directory_path() /
            ("skinning-render-" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
             "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir); // kept for a look when a test fails
    }

    // Renders `times` with a program into `out` and returns what it printed.
    std::string render(const std::string& program, const std::string& times, const fs::path& out,
                       const std::string& extra = "") {
        const auto r = run_program(quoted(program) + " --render " + times + " --size 256x256 --out " +
                                   quoted(out.string()) + " " + extra);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return r.output;
    }

    static std::string bytes(const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    fs::path dir;
};

TEST_F(HeadlessRender, ShowsTheWholeFigureInsideTheFrame) {
    const std::string printed = render(REFERENCE_PROGRAM, "0.5", dir);
    const fs::path file = dir / "t_0.500.png";
    EXPECT_NE(printed.find(file.string()), std::string::npos) << "the program prints the files it wrote:\n"
                                                              << printed;
    const fw::image img = fw::read_image(file);
    ASSERT_EQ(img.width, 256);
    ASSERT_EQ(img.height, 256);
    const auto c = test_support::figure_coverage(img);
    EXPECT_GT(c.pixels, 256 * 256 / 20) << "the figure covers under 5% of the frame";
    EXPECT_GT(c.min_x, 0) << "the figure touches the left edge";
    EXPECT_GT(c.min_y, 0) << "the figure touches the top edge";
    EXPECT_LT(c.max_x, 255) << "the figure touches the right edge";
    EXPECT_LT(c.max_y, 255) << "the figure touches the bottom edge";
}

TEST_F(HeadlessRender, SameTimeGivesIdenticalBytes) {
    render(REFERENCE_PROGRAM, "1.25", dir / "a");
    render(REFERENCE_PROGRAM, "1.25", dir / "b");
    const std::string a = bytes(dir / "a" / "t_1.250.png"), b = bytes(dir / "b" / "t_1.250.png");
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "two renders of the same moment differ";
}

TEST_F(HeadlessRender, DifferentTimesGiveDifferentImages) {
    render(REFERENCE_PROGRAM, "0,1.5,3", dir);
    const std::string t0 = bytes(dir / "t_0.000.png"), t1 = bytes(dir / "t_1.500.png"),
                      t3 = bytes(dir / "t_3.000.png");
    EXPECT_NE(t0, t1);
    EXPECT_NE(t1, t3);
    EXPECT_NE(t0, t3);
}

TEST_F(HeadlessRender, StudentSkeletonRunsAndStandsStill) {
    // The untouched skeleton shows the rest pose whatever the time: its stubs are neutral.
    render(STUDENT_PROGRAM, "0,2.5", dir);
    const std::string t0 = bytes(dir / "t_0.000.png"), t2 = bytes(dir / "t_2.500.png");
    ASSERT_FALSE(t0.empty());
    EXPECT_EQ(t0, t2);
    EXPECT_GT(test_support::figure_coverage(fw::read_image(dir / "t_0.000.png")).pixels, 256 * 256 / 20);
}

TEST_F(HeadlessRender, RendersTheSixStaticPoses) {
    render(REFERENCE_PROGRAM, "0", dir, "--skeleton");
    const auto r = run_program(quoted(REFERENCE_PROGRAM) + " --render-poses --size 128x128 --out " +
                               quoted(dir.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int k = 0; k < 6; ++k) EXPECT_TRUE(fs::exists(dir / ("pose_" + std::to_string(k) + ".png"))) << k;
    EXPECT_NE(bytes(dir / "pose_0.png"), bytes(dir / "pose_1.png"));
}

// --pose is checked against the model's own pose count, before any window opens.
TEST(BadFiles, PoseBeyondTheModelsLastExitsWithOne) {
    const auto r = run_program(quoted(REFERENCE_PROGRAM) + " --pose 6");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--pose 6: the model has 6 poses, 0 to 5"), std::string::npos) << r.output;
}

// Another model through --assets: every one of its poses is drawn, whole and inside the default
// camera's frame, also when its files have the course's 2021 names.
TEST_F(HeadlessRender, RendersEveryPoseOfAnotherModelInsideTheFrame) {
    const fs::path model = dir / "model";
    fs::create_directories(model);
    for (const auto& entry : fs::directory_iterator(fs::path(SKINNING_SOURCE_DIR) / "assets/short_human")) {
        const std::string name = entry.path().filename().string();
        const std::string renamed = name == "mesh.bin"       ? "human.bin"
                                    : name == "skeleton.bin" ? "bones.bin"
                                                             : name;
        fs::copy_file(entry.path(), model / renamed);
    }
    const auto r = run_program(quoted(REFERENCE_PROGRAM) + " --render-poses --size 128x128 --assets " +
                               quoted(model.string()) + " --out " + quoted(dir.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int k = 0; k < 8; ++k) {
        SCOPED_TRACE("pose " + std::to_string(k));
        const fs::path file = dir / ("pose_" + std::to_string(k) + ".png");
        ASSERT_TRUE(fs::exists(file));
        const auto c = test_support::figure_coverage(fw::read_image(file));
        EXPECT_GT(c.pixels, 128 * 128 / 40);
        EXPECT_TRUE(c.min_x > 0 && c.min_y > 0 && c.max_x < 127 && c.max_y < 127) << "touches an edge";
    }
    EXPECT_FALSE(fs::exists(dir / "pose_8.png"));
}

struct bad_command {
    std::string arguments, message;
};

class WrongUse : public testing::TestWithParam<bad_command> {};

TEST_P(WrongUse, PrintsUsageAndExitsWithTwo) {
    const auto r = run_program(quoted(REFERENCE_PROGRAM) + " " + GetParam().arguments);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("usage: skinning_reference"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Flags, WrongUse,
                         testing::Values(bad_command{"--bogus", "unknown argument '--bogus'"},
                                         bad_command{"--render", "--render needs a value"},
                                         bad_command{"--render 1,x", "'x' is not a number"},
                                         bad_command{"--render 0,-0.5", "'-0.5' is negative"},
                                         bad_command{"--render 1 --size 64", "not WIDTHxHEIGHT"},
                                         bad_command{"--render 1 --size 0x64", "from 16 to 8192"},
                                         bad_command{"--pose -1", "from 0 to 1000"},
                                         bad_command{"--render 1 --frames 3", "are for the window"}));

// The reference's two skinnings of the same moment: the same figure, moved otherwise only where two
// bones blend (a share of the pixels, not the whole picture); --skinning takes lbs or dq only.
TEST_F(HeadlessRender, DualQuaternionsDrawTheSameFigureOtherwiseWhereBonesBlend) {
    render(REFERENCE_PROGRAM, "2.5", dir / "lbs");
    render(REFERENCE_PROGRAM, "2.5", dir / "dq", "--skinning dq");
    const fw::image lbs = fw::read_image(dir / "lbs/t_2.500.png"),
                    dq = fw::read_image(dir / "dq/t_2.500.png");
    ASSERT_EQ(lbs.rgba.size(), dq.rgba.size());
    long differing = 0;
    for (std::size_t i = 0; i < lbs.rgba.size(); i += 4)
        differing += lbs.rgba[i] != dq.rgba[i] || lbs.rgba[i + 1] != dq.rgba[i + 1] ||
                     lbs.rgba[i + 2] != dq.rgba[i + 2];
    const long figure = test_support::figure_coverage(lbs).pixels;
    EXPECT_GT(differing, 0);
    EXPECT_LT(differing, figure / 2) << "dual quaternions move the figure as a whole: not the same pose";
    const auto wrong = run_program(quoted(REFERENCE_PROGRAM) + " --skinning quaternions --render 0");
    EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
    EXPECT_NE(wrong.output.find("'quaternions' is neither lbs"), std::string::npos) << wrong.output;
}

// The column of `img` (x from `from` to `to`) with the fewest figure pixels, and that count.
int thinnest_column(const fw::image& img, int from, int to) {
    int thinnest = img.height;
    const std::uint8_t* bg = img.rgba.data();
    for (int x = from; x < to; ++x) {
        int count = 0;
        for (int y = 0; y < img.height; ++y) {
            const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
            count += std::abs(p[0] - bg[0]) > 8 || std::abs(p[1] - bg[1]) > 8 || std::abs(p[2] - bg[2]) > 8;
        }
        thinnest = std::min(thinnest, count);
    }
    return thinnest;
}

// Stage 6's slide: the twisted tube collapses at its joint under the linear blend (left half) and
// keeps its thickness under dual quaternions (right half).
TEST_F(HeadlessRender, TheCandyWrapperFigureCollapsesOnlyUnderTheLinearBlend) {
    fs::create_directories(dir);
    const fs::path file = dir / "candy_wrapper.png";
    const auto r =
        run_program(quoted(SLIDE_FIGURES_PROGRAM) + " candy-wrapper " + quoted(file.string()) + " 960x320");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fw::image img = fw::read_image(file);
    ASSERT_EQ(img.width, 960);
    // The joint is in the middle of each half (the camera looks at it): the thinnest column near it.
    const int lbs = thinnest_column(img, 240 - 30, 240 + 30), dq = thinnest_column(img, 720 - 30, 720 + 30);
    EXPECT_GT(dq, 20) << "the dual-quaternion tube is drawn";
    EXPECT_LT(lbs * 3, dq) << "the linear blend's neck, " << lbs << " pixels, against " << dq;
}

TEST(BadFiles, MissingShaderIsNamedAndExitsWithOne) {
    const auto r =
        run_program(quoted(REFERENCE_PROGRAM) + " --render 0 --out /dev/null/x --shader no/such.vert");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("no/such.vert"), std::string::npos) << r.output;
}

TEST(BadFiles, ShaderCompileErrorShowsFileAndLine) {
    const fs::path file = fs::temp_directory_path() / ("broken-" + std::to_string(::getpid()) + ".vert");
    std::ofstream(file) << "#version 330 core\nvoid main()\n{\n    gl_Position = oops;\n}\n";
    const auto r = run_program(quoted(REFERENCE_PROGRAM) + " --render 0 --out " +
                               quoted((fs::temp_directory_path() / "unused").string()) + " --shader " +
                               quoted(file.string()));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(file.string() + ":4:"), std::string::npos) << r.output;
    fs::remove(file);
}

} // namespace
