#!/usr/bin/env bash
# `magfx replay --junit/--json` on a corrupted vector set: the XML must parse (python3's
# xml.etree) and its failures must name the corrupted column, record and bit; the JSON must
# parse and say the same. Usage: replay_junit.sh MAGFX_BINARY WORK_DIR
set -euo pipefail
magfx=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$magfx" vectors --spec default-16 --scenario random --count 300 --seed 7 --out "$work/set" >/dev/null
"$magfx" replay --vectors "$work/set" --junit "$work/clean.xml" >/dev/null
# Flip one bit of one expected word: bit 3 of record 123 of level_y (a seeded, named choice).
python3 - "$work/set/level_y.hex" <<'PY'
import sys
p = sys.argv[1]
lines = open(p).read().split("\n")
words = [i for i, l in enumerate(lines) if l and not l.startswith("//")]
i = words[123]
lines[i] = format(int(lines[i], 16) ^ (1 << 3), "0%dx" % len(lines[i]))
open(p, "w").write("\n".join(lines))
PY
if "$magfx" replay --vectors "$work/set" --junit "$work/bad.xml" --json "$work/bad.json" >"$work/out.txt"; then
  echo "FAIL: replay passed a corrupted set"; exit 1
fi
python3 - "$work/clean.xml" "$work/bad.xml" "$work/bad.json" <<'PY'
import json, sys
import xml.etree.ElementTree as ET
clean, bad, js = sys.argv[1:4]
c = ET.parse(clean).getroot()
assert c.tag == "testsuites" and c.get("failures") == "0", "clean set: failures"
assert int(c.get("tests")) > 50, "clean set: too few testcases"
root = ET.parse(bad).getroot()
cases = root.findall("./testsuite/testcase")
assert int(root.get("tests")) == len(cases), "tests attribute differs from the testcases"
failed = {(t.get("classname"), t.get("name")): t.find("failure").get("message")
          for t in cases if t.find("failure") is not None}
assert int(root.get("failures")) == len(failed), "failures attribute differs"
msg = failed[("magfx replay.fixed model", "level_y")]
for want in ("record 123", "column level_y", "stage tilt", "bit 3 differs"):
    assert want in msg, "fixed-model failure lacks '%s': %s" % (want, msg)
assert ("magfx replay.SHA-256", "level_y.hex") in failed, "no SHA-256 failure"
assert ("magfx replay.rtl-model serial", "level_y") in failed, "no rtl-model failure"
others = [k for k in failed if "level_y" not in k[1]]
assert not others, "unexpected failures: %s" % others
d = json.load(open(js))
assert d["ok"] is False
m = [x for x in d["cases"] if x["check"] == "fixed model" and x["name"] == "level_y"][0]
assert m["first_mismatch"]["record"] == 123 and m["first_mismatch"]["bits"] == [3], m
print("replay --junit/--json: %d testcases, %d failures, all naming level_y record 123 bit 3"
      % (len(cases), len(failed)))
PY
