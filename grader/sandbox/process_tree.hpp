#pragma once
// How much processor time a child and everything it started have had, read from /proc: CPU time,
// not the clock, decides that a child runs endlessly, whatever else the machine is doing; and the
// time its threads stood ready but waited for a processor tells a busy machine from a child that
// slept or blocked.

#include <sys/types.h>

namespace grader {

struct tree_times {
    double cpu_seconds = 0.0;     // user + system time of the live processes and of those they reaped
    double waiting_seconds = 0.0; // time their threads were ready to run but no processor was free
    int processes = 0;            // found alive (0: the root has ended)
};

// The process `root` and its descendants (by parent, whatever session or group they moved to).
// A snapshot: what ended and was not reaped by one of them is not counted.
// `with_waiting`: also read every thread's schedstat (a file per thread), which only the last look
// before a timeout needs.
tree_times measure_tree(pid_t root, bool with_waiting = false);

} // namespace grader
