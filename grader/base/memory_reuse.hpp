#pragma once
// For the grader and its runner: short-lived processes that move a few buffers of megabytes (stage
// 3's vertices, 6.6 MB a reply). By default glibc maps each such buffer afresh and unmaps it when
// freed, and the page faults of fresh pages cost more than the copies (6% of a grading's CPU on
// the course's virtual machines). Kept and reused instead.

#include <malloc.h>

namespace grader {

inline void reuse_freed_memory() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20); // the most glibc allows: every buffer of ours from the heap
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
}

} // namespace grader
