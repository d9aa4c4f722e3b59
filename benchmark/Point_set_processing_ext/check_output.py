#!/usr/bin/python3
"""Runs a benchmark or study and checks the figures it prints, so that its smoke test fails when
a figure leaves its stated range (CTest's PASS_REGULAR_EXPRESSION would ignore the exit code and
accept any number).

usage: check_output.py [CHECK ...] -- PROGRAM [ARGUMENTS ...]

checks:
  --json KEY OP NUMBER     the JSON object the program prints last: KEY OP NUMBER (a.b for a
                           member of a member, a.2 for an element of a list)
  --value REGEX OP NUMBER  the first group of the first match of REGEX in the output, as a number
  --compare REGEX OP REGEX the first groups of the two regular expressions' first matches
  --pairs REGEX TOLERANCE COUNT
                           every match of REGEX has its two groups within TOLERANCE of each other
                           (ours next to the thesis's), and there are at least COUNT matches
  --text REGEX             REGEX occurs in the output
OP is one of < <= > >= ==.
"""
import json
import operator
import re
import subprocess
import sys

OPERATORS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge, "==": operator.eq}


def first_number(pattern, output):
    match = re.search(pattern, output, re.S)
    return None if match is None else float(match.group(1))


def main(argv):
    if "--" not in argv:
        print(__doc__)
        return 2
    split = argv.index("--")
    checks, command = argv[:split], argv[split + 1:]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sys.stdout.write(done.stdout)
    sys.stderr.write(done.stderr)
    if done.returncode != 0:
        print("FAILED: %s exited with %d" % (" ".join(command), done.returncode))
        return 1
    output = done.stdout
    failures = 0
    at = 0
    while at < len(checks):
        kind = checks[at]
        if kind == "--text":
            pattern = checks[at + 1]
            ok = re.search(pattern, output, re.S) is not None
            print("%s: /%s/ %s" % ("ok" if ok else "FAILED", pattern, "found" if ok else "not found"))
            at += 2
        elif kind == "--compare":
            left, op, right = checks[at + 1], checks[at + 2], checks[at + 3]
            at += 4
            a, b = first_number(left, output), first_number(right, output)
            ok = a is not None and b is not None and OPERATORS[op](a, b)
            print("%s: /%s/ = %s %s /%s/ = %s" % ("ok" if ok else "FAILED", left, a, op, right, b))
        elif kind == "--pairs":
            pattern, tolerance, count = checks[at + 1], float(checks[at + 2]), int(checks[at + 3])
            at += 4
            pairs = [(float(m.group(1)), float(m.group(2))) for m in re.finditer(pattern, output)]
            worst = max((abs(a - b) for a, b in pairs), default=float("inf"))
            ok = len(pairs) >= count and worst <= tolerance
            print("%s: %d pairs of /%s/ (at least %d), largest gap %g (at most %g)"
                  % ("ok" if ok else "FAILED", len(pairs), pattern, count, worst, tolerance))
        elif kind in ("--json", "--value"):
            key, op, bound = checks[at + 1], checks[at + 2], float(checks[at + 3])
            at += 4
            if kind == "--json":
                lines = [l for l in output.splitlines() if l.strip().startswith("{")]
                try:
                    value = json.loads(lines[-1])
                    for part in key.split("."):
                        value = value[int(part)] if isinstance(value, list) else value[part]
                except (IndexError, KeyError, ValueError) as error:
                    print("FAILED: no %s in the JSON output (%r)" % (key, error))
                    failures += 1
                    continue
            else:
                match = re.search(key, output, re.S)
                if match is None:
                    print("FAILED: /%s/ not found" % key)
                    failures += 1
                    continue
                value = match.group(1)
            value = float(value)
            ok = OPERATORS[op](value, bound)
            print("%s: %s = %g %s %g" % ("ok" if ok else "FAILED", key, value, op, bound))
        else:
            print("unknown check %s" % kind)
            return 2
        failures += not ok
    if failures:
        print("%d check(s) failed" % failures)
        return 1
    return 0


sys.exit(main(sys.argv[1:]))
