#!/usr/bin/env python3
"""Table-driven tests of the magfx command: runs the cases of tests/cli/cases/*.cases.

A case file holds cases in this format (blank lines and '#' comment lines between cases are
ignored; every other line must be one of these, or the file is rejected naming file and line):

    ## <case name: words_with_underscores, unique in the file>
    # optional comment lines
    $ <shell command line, run by bash in a fresh empty temp dir>
    exit <N>               expected exit code of the LAST command line (exactly one per case)
    stderr <text>          stderr of the last command must contain <text> (literal)
    stdout <text>          same for stdout
    not-stderr <text>      stderr of the last command must NOT contain <text>
    not-stdout <text>      stdout of the last command must NOT contain <text>
    file-unchanged <path>  a file created by an earlier $ line must be byte-identical afterwards

Every '$' line but the last is setup and must exit 0. The commands see MAGFX (the magfx binary),
MAGFX_SRC (the source root, read-only) and MAGFX_TIMEOUT (seconds per command line, default 60);
a command line that runs longer is killed and its case fails (a hang is a failure). Any command
whose stderr holds a sanitizer report fails its case.

    run_cases.py --magfx PATH --src DIR FILE...   run the cases, print failures and a summary
    run_cases.py --list [--min N] FILE...         count the cases (fail below N)
Exit code: 0 all passed, 1 a case failed (or fewer than --min cases), 2 a malformed case file.
"""

import argparse
import hashlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SANITIZER_REPORTS = ("runtime error:", "ERROR: AddressSanitizer", "ERROR: LeakSanitizer")
TEXT_CHECKS = ("stderr", "stdout", "not-stderr", "not-stdout")
NAME = re.compile(r"^[A-Za-z0-9_]+$")
SHOWN_OUTPUT = 2000  # characters of a failing command's output shown in the report


class MalformedCases(Exception):
    """A case file that does not follow the format; the message names file and line."""


class Case:
    def __init__(self, path, line, name):
        self.path, self.line, self.name = path, line, name
        self.commands = []  # (line number, command text)
        self.exit = None
        self.checks = []  # (kind, text)
        self.unchanged = []  # paths relative to the case's folder

    def where(self):
        return f"{self.path}:{self.line}"


def parse_cases(path):
    """The cases of one file; raises MalformedCases naming the file and line of the first error."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except (OSError, UnicodeDecodeError) as e:
        raise MalformedCases(f"{path}: cannot read: {e}")
    cases, case, names = [], None, set()

    def fail(number, message):
        raise MalformedCases(f"{path}:{number}: {message}")

    def finish(case, number):
        if case is None:
            return
        if not case.commands:
            fail(case.line, f"case '{case.name}' has no '$' command line")
        if case.exit is None:
            fail(case.line, f"case '{case.name}' has no 'exit <N>' line")

    for number, raw in enumerate(lines, start=1):
        line = raw.rstrip("\r")
        if line.startswith("## ") or line == "##":
            finish(case, number)
            name = line[3:].strip()
            if not NAME.match(name):
                fail(number, f"case name '{name}' must be words_with_underscores")
            if name in names:
                fail(number, f"case name '{name}' appears twice")
            names.add(name)
            case = Case(path, number, name)
            cases.append(case)
            continue
        if not line.strip() or line.startswith("#"):
            continue
        if case is None:
            fail(number, f"'{line}' before the first '## <case name>' line")
        if line.startswith("$ ") or line == "$":
            if case.exit is not None or case.checks or case.unchanged:
                fail(number, f"case '{case.name}': '$' line after the checks")
            command = line[2:].strip()
            if not command:
                fail(number, f"case '{case.name}': empty '$' line")
            case.commands.append((number, command))
            continue
        keyword, _, value = line.partition(" ")
        value = value.strip()
        if not case.commands:
            fail(number, f"case '{case.name}': '{keyword}' before any '$' line")
        if keyword == "exit":
            if case.exit is not None:
                fail(number, f"case '{case.name}': a second 'exit' line")
            if not re.fullmatch(r"[0-9]{1,3}", value) or int(value) > 255:
                fail(number, f"case '{case.name}': exit '{value}' is not a code 0..255")
            case.exit = int(value)
        elif keyword in TEXT_CHECKS:
            if not value:
                fail(number, f"case '{case.name}': '{keyword}' without text")
            case.checks.append((keyword, value))
        elif keyword == "file-unchanged":
            if not value or os.path.isabs(value) or ".." in value.split("/"):
                fail(number, f"case '{case.name}': file-unchanged '{value}' must be a path "
                     "inside the case's folder")
            case.unchanged.append(value)
        else:
            fail(number, f"case '{case.name}': unknown line '{line}' (expected $, exit, stdout, "
                 "stderr, not-stdout, not-stderr or file-unchanged)")
    finish(case, len(lines))
    return cases


def run_command(command, folder, env, timeout):
    """(exit code or None on timeout, stdout, stderr, seconds) of one bash command line."""
    start = time.monotonic()
    process = subprocess.Popen(["bash", "-c", command], cwd=folder, env=env,
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = process.communicate(timeout=timeout)
        code = process.returncode
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)  # the whole group: bash and what it started
        out, err = process.communicate()
        code = None
    text = lambda b: b.decode("utf-8", errors="replace")
    return code, text(out), text(err), time.monotonic() - start


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def shown(text):
    if len(text) <= SHOWN_OUTPUT:
        return text
    return text[:SHOWN_OUTPUT] + f"... ({len(text) - SHOWN_OUTPUT} more characters)"


def remove_folder(folder):
    # A case may leave a folder without permissions (chmod 000): give them back, then delete.
    for root, dirs, _ in os.walk(folder):
        for d in dirs:
            try:
                os.chmod(os.path.join(root, d), 0o700, follow_symlinks=False)
            except OSError:
                pass
    shutil.rmtree(folder, ignore_errors=True)


def run_case(case, env, timeout):
    """The list of problems of one case (empty when it passes)."""
    folder = tempfile.mkdtemp(prefix="magfx-cli-")
    problems = []
    try:
        for number, command in case.commands[:-1]:
            code, out, err, _ = run_command(command, folder, env, timeout)
            if code is None:
                return [f"setup line {number} did not finish within {timeout:g} s: {command}"]
            if any(r in err for r in SANITIZER_REPORTS):
                return [f"sanitizer report in stderr of setup line {number}: {command}\n"
                        f"stderr:\n{shown(err)}"]
            if code != 0:
                return [f"setup line {number} exited {code}: {command}\nstderr:\n{shown(err)}"]
        before = {}
        for path in case.unchanged:
            full = os.path.join(folder, path)
            if not os.path.isfile(full):
                return [f"file-unchanged {path}: no such file after the setup lines"]
            before[path] = digest(full)
        number, command = case.commands[-1]
        code, out, err, seconds = run_command(command, folder, env, timeout)
        if code is None:
            return [f"did not finish within {timeout:g} s (a hang)"]
        if any(r in err for r in SANITIZER_REPORTS):
            problems.append("sanitizer report in stderr")
        if code != case.exit:
            problems.append(f"exit {code}, expected {case.exit}")
        for kind, text in case.checks:
            stream = err if kind.endswith("stderr") else out
            if kind.startswith("not-") and text in stream:
                problems.append(f"{kind.removeprefix('not-')} contains '{text}'")
            elif not kind.startswith("not-") and text not in stream:
                problems.append(f"{kind} lacks '{text}'")
        for path, was in before.items():
            full = os.path.join(folder, path)
            if not os.path.isfile(full):
                problems.append(f"file-unchanged {path}: removed")
            elif digest(full) != was:
                problems.append(f"file-unchanged {path}: changed")
        if problems:
            problems.append(f"stdout:\n{shown(out)}\nstderr:\n{shown(err)}")
        return problems
    finally:
        remove_folder(folder)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="+", help="case files")
    parser.add_argument("--magfx", help="the magfx binary (MAGFX of the commands)")
    parser.add_argument("--src", help="the source root (MAGFX_SRC of the commands)")
    parser.add_argument("--timeout", type=float, help="seconds per command line "
                        "(default: $MAGFX_TIMEOUT or 60)")
    parser.add_argument("--list", action="store_true", help="only count the cases")
    parser.add_argument("--min", type=int, default=0, help="with --list: fail below this count")
    parser.add_argument("--only", help="run only the cases whose name matches this regex")
    args = parser.parse_args()

    try:
        per_file = [(path, parse_cases(path)) for path in args.files]
    except MalformedCases as e:
        print(f"run_cases.py: malformed case file: {e}", file=sys.stderr)
        return 2
    total = sum(len(cases) for _, cases in per_file)
    if args.list:
        for path, cases in per_file:
            print(f"{len(cases):5d} {path}")
        print(f"{total:5d} cases in {len(per_file)} files")
        if total < args.min:
            print(f"run_cases.py: {total} cases, fewer than the required {args.min}",
                  file=sys.stderr)
            return 1
        return 0

    if not args.magfx or not args.src:
        parser.error("--magfx and --src are needed to run cases (or give --list)")
    timeout = args.timeout or float(os.environ.get("MAGFX_TIMEOUT") or 60)
    env = dict(os.environ, MAGFX=os.path.abspath(args.magfx),
               MAGFX_SRC=os.path.abspath(args.src), MAGFX_TIMEOUT=f"{timeout:g}")
    only = re.compile(args.only) if args.only else None
    passed, failed, start = 0, 0, time.monotonic()
    for path, cases in per_file:
        for case in cases:
            if only and not only.search(case.name):
                continue
            problems = run_case(case, env, timeout)
            if not problems:
                passed += 1
                continue
            failed += 1
            print(f"FAIL {case.where()}: {case.name}")
            for number, command in case.commands:
                print(f"  $ {command}")
            expected = [f"exit {case.exit}"] + [f"{k} {t}" for k, t in case.checks]
            expected += [f"file-unchanged {p}" for p in case.unchanged]
            print("  expected: " + "; ".join(expected))
            for problem in problems:
                print("  " + problem.replace("\n", "\n    "))
    print(f"{passed} passed, {failed} failed, {passed + failed} cases "
          f"({time.monotonic() - start:.1f} s)")
    return 1 if failed or passed + failed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
