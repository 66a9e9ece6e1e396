#pragma once
// Where a check's answers come from: a child process running some stage functions (task_runner),
// or, for the reference in the student kit, the answers the reference gave when the kit was made
// (golden/golden_source.hpp). The checks ask both kinds the same way.

#include "runner/protocol.hpp"

#include <string>

namespace grader {

// Whose fault it is that a task did not give its answer. The student's code runs inside the child,
// so whatever the child does (crash, exception, endless loop, a limit, exit()) is the student's;
// the grader's are its runner's own failures and replies it cannot read; the machine's, a child
// that cannot start or get an OpenGL context.
enum class fault { student, grader, machine };

struct task_reply {
    bool ok = false;
    reply_status status = reply_status::runner_error;
    fault blame = fault::student; // when not ok
    std::string payload;          // when ok
    std::string problem;          // when not ok: "crashed with a segmentation fault (SIGSEGV)", ...
    std::string output;           // what the child printed (capped), for the report's details
};

class task_source {
  public:
    virtual ~task_source() = default;
    // The reply to one task's request (runner/protocol.hpp).
    virtual task_reply run(task t, const std::string& request) const = 0;
};

} // namespace grader
