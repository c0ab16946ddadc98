#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs FiberSurfacesRender for one ctest case and checks its exit status and output.

    main_program_test.py --program EXE [checks] -- PROGRAM ARGUMENTS...

--expect-exit N      the exit status the program must return (default 0); a crash (signal)
                     always fails
--expect-text TEXT   a text that must appear in stdout + stderr (repeatable)
--skip-unless PATH   print "SKIPPED: ..." and stop when PATH does not exist (ctest marks the
                     test skipped through SKIP_REGULAR_EXPRESSION); for the shared data sets,
                     which are not part of the repository
--move-vertex SRC DST OLD NEW
                     before running, write DST: the polygon file SRC with its line OLD
                     replaced by NEW (a moved vertex; fails when SRC has no such line)
--round-trip         the program prints the default polygon as --polygon "..."; run it again
                     with that polygon and require the same image (no changed pixel)

CMake splits arguments at ';', so the polygons' ';' are written %3B in the test definitions:
it is replaced by ';' in every argument and expected text.
"""
import argparse
import os
import re
import subprocess
import sys


def run(command):
    print("$ " + " ".join('"%s"' % c if (" " in c or ";" in c or not c) else c for c in command))
    sys.stdout.flush()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True)
    print(result.stdout)
    return result.returncode, result.stdout


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True)
    parser.add_argument("--expect-exit", type=int, default=0)
    parser.add_argument("--expect-text", action="append", default=[])
    parser.add_argument("--skip-unless", action="append", default=[])
    parser.add_argument("--move-vertex", nargs=4, metavar=("SRC", "DST", "OLD", "NEW"))
    parser.add_argument("--round-trip", action="store_true")
    parser.add_argument("arguments", nargs=argparse.REMAINDER)
    options = parser.parse_args()
    arguments = options.arguments[1:] if options.arguments[:1] == ["--"] else options.arguments
    arguments = [a.replace("%3B", ";") for a in arguments]
    options.expect_text = [t.replace("%3B", ";") for t in options.expect_text]

    for path in options.skip_unless:
        if not os.path.exists(path):
            print("SKIPPED: %s does not exist (the shared data sets are not part of the "
                  "repository; see BENCHMARKS.md)" % path)
            return 0

    if options.move_vertex:
        source, target, old, new = options.move_vertex
        with open(source) as f:
            lines = f.read().split("\n")
        if old not in lines:
            fail("%s has no line '%s' to move" % (source, old))
        lines[lines.index(old)] = new
        with open(target, "w") as f:
            f.write("\n".join(lines))
        print("Wrote %s: %s with the vertex '%s' moved to '%s'" % (target, source, old, new))

    code, output = run([options.program] + arguments)
    if code < 0:
        fail("the program crashed (signal %d)" % -code)
    if code != options.expect_exit:
        fail("exit status %d, expected %d" % (code, options.expect_exit))
    for text in options.expect_text:
        if text not in output:
            fail("the output lacks: %s" % text)

    if options.round_trip:
        printed = re.findall(r'--polygon "([^"]*)"', output)
        if len(printed) != 1:
            fail("expected the program to print one default polygon as --polygon \"...\"")
        if "--output" not in arguments:
            fail("--round-trip needs the program's --output")
        first = arguments[arguments.index("--output") + 1]
        again = list(arguments)
        again[again.index("--output") + 1] = os.path.splitext(first)[0] + "-again.png"
        again += ["--polygon", printed[0], "--compare", first, "--threshold", "0",
                  "--changed-pixels", "0"]
        code, output = run([options.program] + again)
        if code != 0:
            fail("the printed polygon, passed back, did not give the same image (exit status %d)"
                 % code)
        if "No polygon given" in output:
            fail("the second run did not take the printed polygon")
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
