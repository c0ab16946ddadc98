#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Checks FiberRenderBenchmark's JSON lines: every record has the required keys with the
right types, and the methods and sections that must be there are there.

    check_benchmark_json.py FILE.jsonl               check a file
    check_benchmark_json.py --run BENCHMARK --json FILE.jsonl
                                                     run BENCHMARK --quick --json FILE first
                                                     (and check it printed its tables)
"""
import argparse
import json
import math
import subprocess
import sys

NUMBER = (int, float)
# key -> (types allowed, may be null)
REQUIRED = {
    "section": (str, False),
    "method": (str, False),
    "dataset": (str, False),
    "dims": (list, False),
    "image": (int, False),
    "polygons": (int, False),
    "segment": (NUMBER, True),
    "macrocell": (int, True),
    "refine": (bool, True),
    "guaranteed": (bool, True),
    "interp": (str, False),
    "band": (NUMBER, True),
    "sample_distance": (NUMBER, True),
    "ms_median": (NUMBER, False),
    "ms_min": (NUMBER, False),
    "ms_max": (NUMBER, False),
    "rms_depth_err_vox": (NUMBER, True),
    "p99_depth_err_vox": (NUMBER, True),
    "missed_px_frac": (NUMBER, True),
    "false_px_frac": (NUMBER, True),
    "edit_ms": (NUMBER, True),
}
METHODS = {"fiber_mapper", "fiber_cpu", "stock_2dtf"}
SECTIONS = {"fiber", "stock", "edit", "scaling", "frame"}
# Every run with all default sections has these (frame is opt-in).
REQUIRED_SECTIONS = {"fiber", "stock", "edit", "scaling"}


def check_record(number, record, errors):
    where = "line %d" % number
    for key, (types, nullable) in REQUIRED.items():
        if key not in record:
            errors.append("%s: missing key %s" % (where, key))
            continue
        value = record[key]
        if value is None:
            if not nullable:
                errors.append("%s: %s is null" % (where, key))
            continue
        # bool is an int in Python: keep booleans out of numeric fields and vice versa
        if isinstance(value, bool) != (types is bool) or not isinstance(value, types):
            errors.append("%s: %s has type %s" % (where, key, type(value).__name__))
        elif isinstance(value, float) and not math.isfinite(value):
            errors.append("%s: %s is not finite" % (where, key))
    if record.get("method") not in METHODS:
        errors.append("%s: unknown method %r" % (where, record.get("method")))
    if record.get("section") not in SECTIONS:
        errors.append("%s: unknown section %r" % (where, record.get("section")))
    dims = record.get("dims")
    if not (isinstance(dims, list) and len(dims) == 3 and all(isinstance(d, int) and d > 0 for d in dims)):
        errors.append("%s: dims must be three positive integers" % where)
    if isinstance(record.get("ms_median"), NUMBER) and not (
            0 < record["ms_min"] <= record["ms_median"] <= record["ms_max"]):
        errors.append("%s: expected 0 < ms_min <= ms_median <= ms_max" % where)
    section = record.get("section")
    if section in ("fiber", "stock"):
        for key in ("rms_depth_err_vox", "p99_depth_err_vox", "missed_px_frac", "false_px_frac"):
            value = record.get(key)
            if not isinstance(value, NUMBER) or isinstance(value, bool) or value < 0:
                errors.append("%s: %s must be a non-negative number in a %s record" % (where, key, section))
        if record.get("reference_hits", 0) <= 0:
            errors.append("%s: the reference hits no pixel" % where)
    if section == "fiber" and (record.get("segment") is None or record.get("macrocell") is None):
        errors.append("%s: a fiber record needs segment and macrocell" % where)
    if section == "stock" and (record.get("band") is None or record.get("sample_distance") is None):
        errors.append("%s: a stock record needs band and sample_distance" % where)
    if section == "edit" and record.get("edit_ms") is None:
        errors.append("%s: an edit record needs edit_ms" % where)


def check_file(path):
    errors = []
    records = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            try:
                record = json.loads(line)
            except json.JSONDecodeError as e:
                errors.append("line %d: not JSON (%s)" % (number, e))
                continue
            if not isinstance(record, dict):
                errors.append("line %d: not an object" % number)
                continue
            check_record(number, record, errors)
            records.append(record)
    methods = {r.get("method") for r in records}
    sections = {r.get("section") for r in records}
    for m in sorted(METHODS - methods):
        errors.append("no record of method %s" % m)
    for s in sorted(REQUIRED_SECTIONS - sections):
        errors.append("no record of section %s" % s)
    interps = {r.get("interp") for r in records if r.get("section") == "fiber"}
    if not {"linear", "bspline"} <= interps:
        errors.append("fiber records need both linear and bspline rows, got %s" % sorted(interps))
    return records, errors


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", nargs="?")
    parser.add_argument("--run", help="benchmark program to run with --quick first")
    parser.add_argument("--json", help="JSON lines file (with --run: where the program writes it)")
    args = parser.parse_args()
    path = args.json or args.file
    if not path:
        parser.error("give a file")
    if args.run:
        result = subprocess.run([args.run, "--quick", "--json", path], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, universal_newlines=True)
        sys.stdout.write(result.stdout)
        if result.returncode != 0:
            print("FAIL: %s exited with %d" % (args.run, result.returncode))
            return 1
        for needed in ("## Fiber surface mapper", "## Stock vtkOpenGLGPUVolumeRayCastMapper",
                       "polygon-edit latency", "## Goals", "FiberRenderBenchmark: done"):
            if needed not in result.stdout:
                print("FAIL: the output lacks %r" % needed)
                return 1
    records, errors = check_file(path)
    for e in errors[:50]:
        print("FAIL: " + e)
    if errors:
        print("FAIL: %d problems in %s" % (len(errors), path))
        return 1
    print("OK: %d well-formed records in %s (%s)" % (len(records), path,
          ", ".join("%s %d" % (m, sum(r["method"] == m for r in records)) for m in sorted(METHODS))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
