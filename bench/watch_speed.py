#!/usr/bin/env python3
"""Save-to-verdict time of grade --watch: how long a student waits, after saving, for the changes.

Starts `grade --watch` on a copy of the reference's files (the public checks), then saves
stages.cpp 7 times as an editor would (a new file renamed over it), each save changing the code
so that it compiles again: in turn the reference's and one whose stage 5 has no easing. Each time
is from the save to the line of the total that ends the grader's answer. Prints each and the median.
Usage: bench/watch_speed.py [build dir, default build/default]"""
import os, select, signal, statistics, subprocess, sys, tempfile, time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build/default"))
right = open(os.path.join(root, "reference/stages.cpp")).read()
wrong = right.replace("float ease(float t) {", "float ease(float t) {\n    return t;", 1)
assert wrong != right, "reference/stages.cpp has no ease() to change"

with tempfile.TemporaryDirectory() as work:
    stages = os.path.join(work, "stages.cpp")
    open(stages, "w").write(right)
    open(os.path.join(work, "skinning.vert"), "w").write(open(os.path.join(root, "reference/skinning.vert")).read())
    grader = subprocess.Popen([os.path.join(build, "grader/grade"), "--watch", "--no-hidden", "--no-colour", work,
                               "--out", os.path.join(work, "report")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    seen = b""

    def wait_for(texts, count):  # until the texts have come `count` times in all
        global seen
        end = time.monotonic() + 300
        while sum(seen.count(t) for t in texts) < count:
            if time.monotonic() > end or grader.poll() is not None:
                sys.exit("grade --watch did not answer:\n" + seen.decode(errors="replace"))
            if select.select([grader.stdout], [], [], 0.5)[0]:
                seen += os.read(grader.stdout.fileno(), 65536)
        return time.monotonic()

    wait_for([b"(Ctrl-C to stop)"], 1)
    times = []
    for k in range(7):
        text = (wrong if k % 2 == 0 else right) + "\n// save %d\n" % k  # compiled anew each time
        open(stages + ".tmp", "w").write(text)
        saved = time.monotonic()
        os.rename(stages + ".tmp", stages)
        answered = wait_for([b"Total: ", b"No change: "], k + 2)  # the first grading printed one
        times.append(answered - saved)
        print("save %d: %.2f s" % (k + 1, times[-1]))
    grader.send_signal(signal.SIGINT)
    grader.wait(timeout=30)
    print("save to verdict: median %.2f s of 7 (min %.2f, max %.2f)" % (statistics.median(times), min(times), max(times)))
