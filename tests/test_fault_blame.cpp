// Whose fault it is when a check gets no answer: the student's code (a failed check, never an
// error), the grader's own runner or the machine (an error that says so). Real child processes of
// the real runner, on the no_stages library (its stage functions all throw, as a student's may).

#include "checks/context.hpp"
#include "core/task_runner.hpp"
#include "model/byte_writer.hpp"
#include "runner/wire.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using grader::error_cause;
using grader::fault;
using grader::task;
using grader::verdict;

class WhoseFault : public testing::Test {
  protected:
    void SetUp() override { fs::permissions(dir_.path, fs::perms(0755)); }
    grader::task_reply run(const fs::path& model_dir, task t, const std::string& request) {
        // As a grading sets them: a sanitizer build's runner cannot take a limit on address space.
        grader::process_limits limits;
        limits.sanitized = recipe_.sanitized;
        const grader::task_runner runner(recipe_, recipe_.no_stages_library_dir,
                                         source_ / "reference/skinning.vert", model_dir, dir_.path / "work",
                                         limits, box_);
        return runner.run(t, request);
    }
    static std::string one_pose(int bones) {
        fw::byte_writer request;
        request.u32(1);
        grader::put_bone_poses(request, std::vector<bone_pose>(static_cast<std::size_t>(bones)));
        return request.data();
    }
    const fs::path source_ = SKINNING_SOURCE_DIR;
    test_support::temp_folder dir_{"skinning-fault"};
    grader::build_recipe recipe_ = grader::load_recipe(GRADER_RECIPE);
    static inline const grader::sandbox box_{grader::sandbox_settings{}};
};

TEST_F(WhoseFault, AStudentsExceptionIsAFailedCheckNamingIt) {
    const grader::task_reply reply = run(source_ / "assets/human", task::compose, one_pose(51));
    ASSERT_FALSE(reply.ok);
    EXPECT_EQ(reply.blame, fault::student) << reply.problem;
    grader::check_result r;
    grader::errored(r, reply);
    EXPECT_EQ(r.outcome, verdict::fail);
    EXPECT_EQ(r.cause, error_cause::none);
    EXPECT_EQ(r.diagnosis, reply.problem);
    EXPECT_NE(r.diagnosis.find("exception"), std::string::npos) << r.diagnosis;
}

TEST_F(WhoseFault, AModelTheRunnerCannotReadIsTheMachines) {
    fs::create_directories(dir_.path / "no-model");
    const grader::task_reply reply = run(dir_.path / "no-model", task::compose, one_pose(51));
    ASSERT_FALSE(reply.ok);
    EXPECT_EQ(reply.blame, fault::machine) << reply.problem << "\n" << reply.output;
    grader::check_result r;
    grader::errored(r, reply);
    EXPECT_EQ(r.outcome, verdict::error);
    EXPECT_EQ(r.cause, error_cause::machine);
    EXPECT_EQ(r.diagnosis.rfind("the grader could not run this check: ", 0), 0u) << r.diagnosis;
}

TEST_F(WhoseFault, ARequestTheRunnerRefusesIsTheGraders) {
    fw::byte_writer request;
    request.u32(1u << 30); // more poses than any request of the grader's
    const grader::task_reply reply = run(source_ / "assets/human", task::compose, request.data());
    ASSERT_FALSE(reply.ok);
    EXPECT_EQ(reply.blame, fault::grader) << reply.problem << "\n" << reply.output;
    grader::check_result r;
    grader::errored(r, reply);
    EXPECT_EQ(r.outcome, verdict::error);
    EXPECT_EQ(r.cause, error_cause::grader);
}

TEST_F(WhoseFault, AReplyThatCameBackButCannotBeReadIsTheGraders) {
    grader::task_reply reply;
    reply.ok = true; // the child answered; the check could not read it
    grader::check_result r;
    grader::errored(r, reply, "sent a malformed reply: cut short");
    EXPECT_EQ(r.outcome, verdict::error);
    EXPECT_EQ(r.cause, error_cause::grader);
    EXPECT_EQ(r.diagnosis, "the grader could not run this check: sent a malformed reply: cut short");
}

} // namespace
