#!/usr/bin/env python3
"""The bad-input battery of issue 20 ("Hostile input"): hundreds of bad inputs over every
subcommand of the built `glissade` command, each checked against the contract of
docs/reliability.md.

    run_battery.py --cli PATH/TO/glissade --source PATH/TO/SOURCE [--jobs 2] [--filter TEXT]
                   [--timeout 60] [--keep DIR] [--list] [--results FILE]

The cases are data (tests/battery/cases.py: families of Case records made by small generator
functions). Every case runs in a directory of its own under a temporary directory, with the
files it needs written there first. For EVERY case the runner checks:

  - the command ends within the timeout (otherwise: a hang) and is not ended by a signal;
  - its exit code is the expected one (2 bad input, 1 the work failed; never 0);
  - stderr has no "internal error" (nor an abort's or a crash's words) and holds a one-line
    reason starting with "error:" (the cases with --quiet check that it is still printed);
  - stderr holds every required text of the case (the file or flag, the key, the OS reason);
  - every watched directory (a pre-populated --out, or the result directory `report` reads) is
    byte for byte what it was before;
  - every JSON file the command wrote holds finite numbers only (no NaN, Infinity, or null
    among numbers).

Before the cases, a short setup runs the good commands whose outputs the cases corrupt (a plan,
a tracking run, an MPC run of the hopper) and checks their JSON the same way.

Prints one line per failure with the reasons, then "N cases: P passed, F failed"; the exit code
is 1 when any case (or the setup) failed, 0 otherwise. Standard library only.
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cases as battery_cases  # noqa: E402  (next to this file)

# Words of a crash or an abort that must never reach stderr.
CRASH_WORDS = ("internal error", "terminate called", "Assertion", "Segmentation fault", "Aborted",
               "AddressSanitizer", "runtime error:", "std::bad_alloc", "core dumped")


def snapshot(directory):
    """Every file under `directory`, relative path -> bytes (directories as None)."""
    out = {}
    if not os.path.isdir(directory):
        return None if not os.path.lexists(directory) else {"": "not a directory"}
    for root, dirs, files in os.walk(directory):
        rel = os.path.relpath(root, directory)
        for d in dirs:
            out[os.path.normpath(os.path.join(rel, d))] = None
        for f in files:
            path = os.path.join(root, f)
            key = os.path.normpath(os.path.join(rel, f))
            try:
                with open(path, "rb") as fh:
                    out[key] = fh.read()
            except OSError as e:
                out[key] = "unreadable: " + str(e)
    return out


def file_stamps(directory):
    """Path -> (size, mtime_ns) of every regular file under `directory`."""
    out = {}
    for root, _, files in os.walk(directory):
        for f in files:
            path = os.path.join(root, f)
            try:
                st = os.lstat(path)
            except OSError:
                continue
            if os.path.isfile(path) and not os.path.islink(path):
                out[path] = (st.st_size, st.st_mtime_ns)
    return out


def non_finite_problems(path):
    """Why the JSON file at `path` holds a non-finite number (empty list if it does not)."""
    problems = []
    try:
        with open(path, "rb") as fh:
            text = fh.read().decode("utf-8", errors="replace")
        data = json.loads(text)  # NaN, Infinity and -Infinity tokens read as non-finite floats
    except (OSError, ValueError) as e:
        return ["not valid JSON (%s)" % e]

    # A null among numbers is how a JSON writer stores NaN or infinity.
    stack = [(data, "$")]
    while stack:
        value, where = stack.pop()
        if isinstance(value, dict):
            stack.extend((v, where + "." + str(k)) for k, v in value.items())
        elif isinstance(value, list):
            numbers = any(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
            for i, v in enumerate(value):
                if v is None and numbers:
                    problems.append("null among numbers at %s[%d]" % (where, i))
                stack.append((v, "%s[%d]" % (where, i)))
        elif isinstance(value, float) and not math.isfinite(value):
            problems.append("non-finite number at " + where)
        if len(problems) > 5:
            break
    return problems


class Context:
    """Paths the cases refer to: {src} the source tree, {fixtures} shared read-only inputs,
    {results} outputs of the setup's good runs."""

    def __init__(self, cli, source, work):
        self.cli = cli
        self.source = source
        self.work = work
        self.fixtures = os.path.join(work, "fixtures")
        self.results = os.path.join(work, "results")

    def expand(self, text, case_dir):
        return (text.replace("{src}", self.source).replace("{fixtures}", self.fixtures)
                .replace("{results}", self.results).replace("{dir}", case_dir)
                .replace("{out}", os.path.join(case_dir, "out")))


def run_command(ctx, argv, timeout, cwd):
    start = time.monotonic()
    try:
        p = subprocess.run([ctx.cli] + argv, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), \
            time.monotonic() - start, None
    except OSError as e:  # the command could not be started
        return None, "", "", time.monotonic() - start, "cannot start: %s" % e
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode("utf-8", "replace")
        err = (e.stderr or b"").decode("utf-8", "replace")
        return None, out, err, time.monotonic() - start, "hang: no exit within %g s" % timeout


def write_files(ctx, case, case_dir):
    for rel, content in case.files.items():
        path = os.path.join(case_dir, ctx.expand(rel, case_dir))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if callable(content):
            content = content(ctx)
        if content is battery_cases.DIRECTORY:
            os.makedirs(path, exist_ok=True)
            continue
        if isinstance(content, str):
            content = ctx.expand(content, case_dir).encode("utf-8")
        with open(path, "wb") as fh:
            fh.write(content)


def populate(ctx, directory):
    """A previous run's outputs (the setup's plan, summary and tracking files; a small stand-in
    for its 650 kB report page, which hundreds of copies would make the slowest part of the
    battery), plus a file of the user's own."""
    os.makedirs(directory, exist_ok=True)
    for run, name in (("opt", "plan.json"), ("opt", "summary.json"), ("track", "tracking.json"),
                      ("track", "trajectory.json")):
        shutil.copyfile(os.path.join(ctx.results, run, name), os.path.join(directory, name))
    with open(os.path.join(directory, "report.html"), "w") as fh:
        fh.write("<html>the report of an earlier run</html>\n")
    with open(os.path.join(directory, "notes.txt"), "w") as fh:
        fh.write("written before the case ran\n")


def run_case(ctx, case, timeout):
    """Runs one case; returns (case, failures, seconds)."""
    case_dir = os.path.join(ctx.work, "cases", case.slug())
    os.makedirs(case_dir)
    try:
        write_files(ctx, case, case_dir)
        if case.setup:
            case.setup(ctx, case_dir)
        out_dir = os.path.join(case_dir, "out")
        if case.prepopulate:
            populate(ctx, out_dir)
        watched = [ctx.expand(w, case_dir) for w in case.watch] + ([out_dir] if case.prepopulate else [])
        before = {w: snapshot(w) for w in watched}
        stamps = file_stamps(case_dir)
        argv = [ctx.expand(a, case_dir) for a in case.args]
    except Exception as e:  # a broken case is a failure of the battery, not of glissade
        return case, ["the case could not be set up: %r" % e], 0.0

    code, stdout, stderr, seconds, hung = run_command(ctx, argv, case.timeout or timeout, case_dir)
    failures = []
    if hung:
        failures.append(hung)
    elif code < 0:
        failures.append("ended by signal %d" % -code)
    elif code not in case.expect_codes():
        failures.append("exit code %d, expected %s" % (code, " or ".join(str(c) for c in case.expect_codes())))
    for word in CRASH_WORDS:
        if word in stderr:
            failures.append("stderr has '%s'" % word)
    error_lines = [line for line in stderr.splitlines() if line.startswith("error:") and line[6:].strip()]
    if not hung and not error_lines:
        failures.append("no one-line 'error: ...' reason on stderr")
    for text in case.contains:
        text = ctx.expand(text, case_dir)
        if text not in stderr:
            failures.append("stderr lacks '%s'" % text)
    for w in watched:
        if snapshot(w) != before[w]:
            failures.append("%s changed" % os.path.relpath(w, case_dir))
    after = file_stamps(case_dir)
    for path, stamp in sorted(after.items()):
        if path.endswith(".json") and stamps.get(path) != stamp:
            for problem in non_finite_problems(path):
                failures.append("%s: %s" % (os.path.relpath(path, case_dir), problem))
    if failures:
        shown = stderr.strip().splitlines()
        failures.append("command: glissade " + " ".join(shorten(a) for a in argv))
        failures.append("stderr: " + (" | ".join(shorten(line, 200) for line in shown[:4]) if shown else "(empty)"))
    return case, failures, seconds


def shorten(text, limit=120):
    return text if len(text) <= limit else text[:limit] + "...(%d chars)" % len(text)


def setup(ctx, timeout):
    """The good runs whose outputs the cases corrupt. Returns a list of failures."""
    os.makedirs(ctx.fixtures)
    os.makedirs(ctx.results)
    for rel, content in battery_cases.fixture_files(ctx).items():
        path = os.path.join(ctx.fixtures, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as fh:
            fh.write(content if isinstance(content, bytes) else content.encode("utf-8"))
    failures = []
    for name, argv in battery_cases.setup_commands(ctx):
        code, stdout, stderr, _, hung = run_command(ctx, argv, timeout, ctx.work)
        if hung or code != 0:
            failures.append("setup '%s' failed (exit %s): %s" % (name, code, stderr.strip()[-500:]))
            continue
        for root, _, files in os.walk(os.path.join(ctx.results, name)):
            for f in files:
                if f.endswith(".json"):
                    for problem in non_finite_problems(os.path.join(root, f)):
                        failures.append("setup '%s': %s: %s" % (name, f, problem))
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cli", required=True, help="the built glissade command")
    parser.add_argument("--source", required=True, help="the source tree (models/, scenarios/)")
    parser.add_argument("--jobs", type=int, default=2, help="cases run concurrently (default 2)")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per case before it counts as a hang")
    parser.add_argument("--filter", default="", help="run only the cases whose id contains this text")
    parser.add_argument("--keep", default="", help="work in this (new) directory and keep it")
    parser.add_argument("--list", action="store_true", help="list the cases by family and exit")
    parser.add_argument("--results", default="", help="also write every case's outcome to this JSON file")
    args = parser.parse_args()

    all_cases = battery_cases.all_cases()
    ids = [c.id for c in all_cases]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        print("battery: duplicate case ids: " + ", ".join(duplicates), file=sys.stderr)
        return 1
    selected = [c for c in all_cases if args.filter in c.id]
    families = {}
    for c in selected:
        families[c.family] = families.get(c.family, 0) + 1
    if args.list:
        for c in selected:
            print(c.id)
        for family, count in families.items():
            print("%-14s %4d" % (family, count))
        print("%d cases" % len(selected))
        return 0

    cli = os.path.abspath(args.cli)
    source = os.path.abspath(args.source)
    if not os.access(cli, os.X_OK):
        print("battery: no executable glissade at " + cli, file=sys.stderr)
        return 1
    if args.keep:
        os.makedirs(args.keep)
        work = os.path.abspath(args.keep)
    else:
        work = tempfile.mkdtemp(prefix="glissade_battery_")
    ctx = Context(cli, source, work)
    start = time.monotonic()
    try:
        setup_failures = setup(ctx, args.timeout)
        for f in setup_failures:
            print("SETUP FAILED: " + f)
        if setup_failures:
            print("0 cases: 0 passed, %d failed (setup)" % len(selected))
            return 1
        outcomes = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            for case, failures, seconds in pool.map(lambda c: run_case(ctx, c, args.timeout), selected):
                outcomes.append((case, failures, seconds))
                if failures:
                    print("FAILED %s (%s)" % (case.id, case.family))
                    for f in failures:
                        print("    " + f)
        failed = sum(1 for _, f, _ in outcomes if f)
        by_family = {}
        for case, failures, _ in outcomes:
            total, bad = by_family.get(case.family, (0, 0))
            by_family[case.family] = (total + 1, bad + (1 if failures else 0))
        print("")
        for family, (total, bad) in by_family.items():
            print("  %-14s %4d cases, %3d failed" % (family, total, bad))
        slowest = sorted(outcomes, key=lambda o: -o[2])[:3]
        print("  slowest: " + ", ".join("%s %.1f s" % (c.id, s) for c, _, s in slowest))
        print("  wall time %.1f s, %d jobs" % (time.monotonic() - start, args.jobs))
        if args.results:
            with open(args.results, "w") as fh:
                json.dump([{"id": c.id, "family": c.family, "passed": not f, "failures": f, "seconds": round(s, 3)}
                           for c, f, s in outcomes], fh, indent=1)
        print("%d cases: %d passed, %d failed" % (len(outcomes), len(outcomes) - failed, failed))
        return 1 if failed else 0
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
