#!/usr/bin/env python3
"""Self-test of run_cases.py: a case with a wrong expectation, a hang, a sanitizer report or a
malformed file must make it fail (so a typo in a case cannot pass), and right cases must pass.

    test_run_cases.py RUNNER MAGFX SRC
"""

import os
import subprocess
import sys
import tempfile

RUNNER, MAGFX, SRC = sys.argv[1:4]

# (what, case file text, expected exit code of the runner, words its output must contain)
SCENARIOS = [
    ("right cases pass",
     "## right\n$ printf 'a\\n' > in.txt\n$ cat in.txt; echo oops >&2; exit 3\nexit 3\n"
     "stdout a\nstderr oops\nnot-stderr nothing\nfile-unchanged in.txt\n\n"
     "## magfx_runs\n# the binary and the source root are passed on\n"
     "$ test -d \"$MAGFX_SRC/specs\" && \"$MAGFX\" --help\nexit 0\nstdout usage: magfx\n",
     0, ["2 passed, 0 failed"]),
    ("wrong exit code", "## wrong_exit\n$ exit 1\nexit 0\n", 1, ["exit 1, expected 0", "FAIL"]),
    ("missing stderr text", "## wrong_text\n$ echo found >&2; exit 2\nexit 2\nstderr absent\n",
     1, ["stderr lacks 'absent'", "$ echo found"]),
    ("forbidden stderr text", "## forbidden\n$ echo bad >&2\nexit 0\nnot-stderr bad\n", 1,
     ["stderr contains 'bad'"]),
    ("missing stdout text", "## no_stdout\n$ echo x\nexit 0\nstdout y\n", 1, ["stdout lacks 'y'"]),
    ("changed file", "## clobber\n$ echo a > f\n$ echo b > f\nexit 0\nfile-unchanged f\n", 1,
     ["file-unchanged f: changed"]),
    ("file-unchanged of a file setup never made", "## none\n$ true\nexit 0\nfile-unchanged f\n",
     1, ["no such file"]),
    ("failing setup line", "## setup\n$ false\n$ true\nexit 0\n", 1, ["setup line 2 exited 1"]),
    ("hang", "## hang\n$ sleep 30\nexit 0\n", 1, ["did not finish within 1 s"]),
    ("sanitizer report", "## ubsan\n$ echo 'x.cpp:1:2: runtime error: signed overflow' >&2\n"
     "exit 0\n", 1, ["sanitizer report"]),
    ("asan report in setup", "## asan\n$ echo '==1==ERROR: AddressSanitizer: x' >&2\n$ true\n"
     "exit 0\n", 1, ["sanitizer report in stderr of setup line 2"]),
    ("unknown keyword", "## typo\n$ true\nexti 0\n", 2, [".cases:3:", "unknown line 'exti 0'"]),
    ("no exit line", "## no_exit\n$ true\nstderr x\n", 2, [".cases:1:", "no 'exit <N>' line"]),
    ("no command", "## empty\nexit 0\n", 2, [".cases:2:", "before any '$' line"]),
    ("bad exit value", "## bad_exit\n$ true\nexit two\n", 2, [".cases:3:", "exit 'two'"]),
    ("empty check text", "## bare\n$ true\nexit 0\nstderr\n", 2, [".cases:4:", "without text"]),
    ("duplicate name", "## twice\n$ true\nexit 0\n## twice\n$ true\nexit 0\n", 2,
     [".cases:4:", "appears twice"]),
    ("command after checks", "## late\n$ true\nexit 0\n$ true\n", 2, [".cases:4:", "after the checks"]),
    ("text before a case", "stderr x\n## a\n$ true\nexit 0\n", 2, [".cases:1:", "before the first"]),
    ("bad name", "## has space\n$ true\nexit 0\n", 2, [".cases:1:", "words_with_underscores"]),
]


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as folder:
        for index, (what, text, want_code, words) in enumerate(SCENARIOS):
            path = os.path.join(folder, f"s{index}.cases")
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            run = subprocess.run([sys.executable, RUNNER, "--magfx", MAGFX, "--src", SRC,
                                  "--timeout", "1", path], capture_output=True, text=True)
            output = run.stdout + run.stderr
            missing = [w for w in words if w not in output]
            if run.returncode != want_code or missing:
                failures += 1
                print(f"FAIL {what}: runner exit {run.returncode} (expected {want_code}), "
                      f"missing {missing}\n{output}")
            else:
                print(f"ok   {what}")
        # --list counts across files and enforces --min.
        paths = [os.path.join(folder, f"s{i}.cases") for i in range(2)]
        listed = subprocess.run([sys.executable, RUNNER, "--list", "--min", "4", *paths],
                                capture_output=True, text=True)
        if listed.returncode != 1 or "3 cases in 2 files" not in listed.stdout:
            failures += 1
            print(f"FAIL --list --min: exit {listed.returncode}\n{listed.stdout}{listed.stderr}")
        else:
            print("ok   --list counts 3 cases and fails below --min 4")
    print(f"{len(SCENARIOS) + 1 - failures} of {len(SCENARIOS) + 1} self-test scenarios behave")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
