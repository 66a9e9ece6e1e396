#!/usr/bin/env python3
"""Compares two gradings of the same submissions, report.json by report.json: the instructor's
grader (--no-hidden; each case graded on its own by tests/test_grader_mutants.cpp, which keeps its
report as INSTRUCTOR_OUT/<case>/report.json) and the student kit's (public mode, the mistake models'
answers read from the golden data, graded as a class). They must agree on everything but `mode` and
where the submission and the grader's runner were: points, verdicts, diagnoses, details.
A check that ran into a time limit in one grading may finish in the other as the machine's load goes,
or say another CPU time: such a check is left out of both, with the totals.
  tests/kit/compare_class_reports.py CLASS_DIR INSTRUCTOR_OUT KIT_OUT
Prints one line per student that differs, with the first difference, and a summary; exits 1 when
any differs or a report is missing."""
import json
import os
import re
import sys

# The grader's own runner is named by its path where a child printed it (a symbol lookup error):
# each grader's is in its own build.
RUNNER = re.compile(r"[^\s:'\"]*/grader/student_runner")


def without_paths(value):
    if isinstance(value, str):
        return RUNNER.sub("student_runner", value)
    if isinstance(value, list):
        return [without_paths(v) for v in value]
    if isinstance(value, dict):
        return {k: without_paths(v) for k, v in value.items()}
    return value


def without(value, text):
    """`value` with every string's `text` (the submission's folder) said as <submission>."""
    if isinstance(value, str):
        return value.replace(text, "<submission>")
    if isinstance(value, list):
        return [without(v, text) for v in value]
    if isinstance(value, dict):
        return {k: without(v, text) for k, v in value.items()}
    return value


def normalised(report):
    report = without_paths(report)
    report.pop("mode", None)
    submission = report.pop("submission", None)
    if submission:
        report = without(report, os.path.abspath(submission))
        report = without(report, submission)
    checks = [dict(c) for c in report.get("checks", [])]
    report["checks"] = checks
    return report


# A check that met a time limit: the CPU time it ran into, or the wall clock with the CPU time it had
# used by then (grader/core/task_runner.cpp), which the load moves by a tenth of a second.
LIMITS = ("timed out", "waited ")


def leave_out_timeouts(a, b):
    for i, (x, y) in enumerate(zip(a["checks"], b["checks"])):
        if x.get("diagnosis", "").startswith(LIMITS) or y.get("diagnosis", "").startswith(LIMITS):
            a["checks"][i] = b["checks"][i] = {"id": x.get("id"), "left out": "timed out"}
            for key in ("points", "passed"):
                a[key] = b[key] = None


def first_difference(a, b, path=""):
    if type(a) is not type(b):
        return f"{path}: {a!r} != {b!r}"
    if isinstance(a, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                return f"{path}/{key}: only in {'the kit' if key in b else 'the instructor'}'s"
            found = first_difference(a[key], b[key], f"{path}/{key}")
            if found:
                return found
        return None
    if isinstance(a, list):
        for i, (x, y) in enumerate(zip(a, b)):
            found = first_difference(x, y, f"{path}[{i}]")
            if found:
                return found
        return None if len(a) == len(b) else f"{path}: {len(a)} entries != {len(b)}"
    return None if a == b else f"{path}: {a!r} != {b!r}"


def main():
    if len(sys.argv) != 4:
        print(__doc__.splitlines()[-3], file=sys.stderr)
        return 2
    class_dir, instructor, kit = sys.argv[1:]
    students = sorted(n for n in os.listdir(class_dir) if os.path.isdir(os.path.join(class_dir, n)))
    different = 0
    for name in students:
        reports = [os.path.join(out, name, "report.json") for out in (instructor, kit)]
        if not all(os.path.isfile(r) for r in reports):
            print(f"compare_class_reports: {name}: no report.json in {' or '.join(reports)}")
            different += 1
            continue
        a, b = (normalised(json.load(open(r, encoding="utf-8"))) for r in reports)
        leave_out_timeouts(a, b)
        found = first_difference(a, b)
        if found:
            print(f"compare_class_reports: {name}: the kit grades otherwise: {found}")
            different += 1
    print(f"compare_class_reports: {class_dir}: {len(students) - different} of {len(students)} "
          "students graded alike by the kit and the instructor's grader")
    return 1 if different or not students else 0


if __name__ == "__main__":
    sys.exit(main())
