#!/usr/bin/env python3
"""Mutation testing of the generated Verilog (scripts/mutate-hdl.sh runs this; docs/hdl.md).

Plants one-line mutants in the generated module files of a spec and architecture - rounding and
overflow parameters, shift amounts, constants (quarter turns, 45 degrees, gains, table entries),
operators, reset and valid/handshake logic - and runs each through the HDL flow of tests/hdl: the
generated testbench on the directed, golden and self-check sets, back to back, then the seeded
stress runs; a pipelined mutant that passes them all also runs the block testbench on block sets.
A mutant is killed when any run FAILs. Survivors with a mechanical argument or listed in
EQUIVALENT (with the argument) count as proven equivalent; any other survivor is reported.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

# Mutants proven equivalent, by (architecture, kind, file, description), with the argument
# (docs/hdl.md, "Mutation testing"). Mutants of dead localparams and those a requantiser's own
# widths settle (width_argument) are recognised without a list.
SINCOS = ("a CORDIC sin/cos result: |value| <= 1 (plus the gain's rounding) in a format with two "
          "integer bits, range [-2, 2), so wrap and saturate agree")
OCTANT = ("the first-octant heading angle, 0 .. 1/8 turn, fits the heading width, so wrap and "
          "saturate agree")
PRODUCT = ("a product of two sin/cos values: |value| <= 1 + 2^-frac in trig_product's two integer "
           "bits, so saturate and wrap agree")
ROTATION_TIE = ("the serial rotation result is read (words after the gain multiply) when Pr = X * "
                "IG or Y * IG, X and Y 30-bit registers; IG = 2 * odd, so a tie (Pr = 2^36 mod "
                "2^37) needs X = 2^35 mod 2^36, which no 30-bit value is: ties are unreachable "
                "and the round-to-nearest modes agree")
ROTATION_FIT = ("a CORDIC rotation keeps the length: the gain-compensated result is at most "
                "|(x_i, y_i)| plus a few LSB of error (cordic_rotate::error_bound_lsb), and "
                "|(x_i, y_i)| <= sqrt(2) 2^(B-1) with B-bit inputs (pitch unit 20 bits: 741 455 "
                "< 2^21; roll unit 21 bits: 1 482 910 < 2^22), so the value never overflows "
                "and wrap and saturate agree")
EQUIVALENT = {}
for _arch, _file, _wire, _why in (
        [("serial", "magfx_heading.v", w, SINCOS) for w in ("tcx_w", "tcy_w", "dcx_w", "dcy_w")]
        + [("pipelined", f, w, SINCOS) for f in ("magfx_sincos_tilt.v", "magfx_sincos_dev.v")
           for w in ("cos_w", "sin_w")]
        + [("serial", "magfx_heading.v", "hr_w", OCTANT),
           ("pipelined", "magfx_atan2_heading.v", "r_w", OCTANT),
           ("serial", "magfx_heading.v", "rf1_w", ROTATION_FIT),
           ("serial", "magfx_heading.v", "rf2_w", ROTATION_FIT)]):
    EQUIVALENT[(_arch, "overflow", _file, f"{_wire} OVF 0 -> 1")] = _why
for _arch, _file, _wire in (("serial", "magfx_heading.v", "tp_w"),
                            ("pipelined", "magfx_tilt.v", "ss_w"),
                            ("pipelined", "magfx_tilt.v", "sc_w")):
    EQUIVALENT[(_arch, "overflow", _file, f"{_wire} OVF 1 -> 0")] = PRODUCT
for _wire in ("rf1_w", "rf2_w"):
    EQUIVALENT[("serial", "rounding", "magfx_heading.v", f"{_wire} RND 6 -> 4")] = ROTATION_TIE
EQUIVALENT[("serial", "handshake", "magfx_heading.v",
            "decode and product register not frozen while the last word waits")] = (
    "the last microcode word only rounds acc (it reads neither the decoded operands nor the "
    "product register), and at its release pc_next is 0 either way, so freezing them is for "
    "power only")
# (Not listed: the pipelined heading unit's magnitude m_w. In magfx_heading only the weak-field
# compare reads it, so its wrap -> saturate and tie-rounding mutants change no pipeline output,
# but the block testbench compares the unit's mag_o port, and its block set kills both.)

RND_ALT = {0: 1, 1: 0, 2: 5, 3: 4, 4: 3, 5: 2, 6: 4, 7: 6}  # a mode differing on ties only


def mutants(text, fname=""):
    """(line index, old line, new line, kind, description) for every mutation site of a file."""
    lines = text.split("\n")
    out = []

    def add(i, new, kind, desc):
        if new != lines[i]:
            out.append((i, lines[i], new, kind, f"{desc} ({fname}:{i + 1})"))

    for i, ln in enumerate(lines):
        s = ln.strip()
        if s.startswith("//"):
            continue
        m = re.search(r"\.RND\((\d)\)", ln)
        if m:
            k = int(m.group(1))
            inst = re.search(r"\.y\((\w+)\)", ln).group(1)
            add(i, ln.replace(m.group(0), f".RND({RND_ALT[k]})"), "rounding",
                f"{inst} RND {k} -> {RND_ALT[k]}")
        m = re.search(r"\.OVF\((\d)\)", ln)
        if m:
            k = int(m.group(1))
            inst = re.search(r"\.y\((\w+)\)", ln).group(1)
            add(i, ln.replace(m.group(0), f".OVF({1 - k if k < 2 else 0})"), "overflow",
                f"{inst} OVF {k} -> {1 - k if k < 2 else 0}")
        m = re.search(r"\.SH\((-?\d+)\)", ln)
        if m:
            k = int(m.group(1))
            inst = re.search(r"\.y\((\w+)\)", ln).group(1)
            add(i, ln.replace(m.group(0), f".SH({k + 1})"), "shift", f"{inst} SH {k} -> {k + 1}")
        for m in re.finditer(r"(<<<|>>>) (\d+)", ln):
            if m.group(2) == "0":
                continue
            new = ln[:m.start()] + f"{m.group(1)} {int(m.group(2)) + 1}" + ln[m.end():]
            add(i, new, "shift", f"'{m.group(0)}' -> {int(m.group(2)) + 1}")
            break
        # CORDIC table entries: serial decode words (T = ...), pipelined stage localparams.
        m = re.search(r"T <?= (\d+)'sd(\d+);", ln) or re.search(r"localparam signed \[\d+:0\] "
                                                           r"T\d+ = (\d+)'sd(\d+);", ln)
        if m:
            v = int(m.group(2))
            if v == 0:  # the decoder's default (no iteration at this word)
                continue
            new = ln[:m.start(2)] + str(v + 1) + ln[m.end(2):]
            add(i, new, "table", f"table entry {v} -> {v + 1}")
            continue
        if ": begin" in s:  # microcode addresses and case items are not constants of the math
            continue
        # Other constants: 'd / 'sd literals of at least 2 (quarter turns, 45 degrees, gains).
        for m in re.finditer(r"(\d+)'(s?)d(\d+)", ln):
            v = int(m.group(3))
            if v < 2:
                continue
            new = ln[:m.start(3)] + str(v - 1) + ln[m.end(3):]
            neg = "-" if ln[:m.start()].endswith("-") else ""  # (names the occurrence)
            add(i, new, "constant", f"{neg}{m.group(0)} -> {neg}{v - 1}")
        # Operators: the first binary + or - of an expression, and comparisons.
        if s.startswith(("wire", "assign")) or "<=" in s:
            m = re.search(r"(?<=[\w)\]]) ([+-]) (?=[\w(])", ln)
            if m and "localparam" not in ln:
                new = ln[:m.start(1)] + ("-" if m.group(1) == "+" else "+") + ln[m.end(1):]
                add(i, new, "operator", f"'{m.group(1)}' -> '{'-' if m.group(1) == '+' else '+'}'")
            m = re.search(r" (>|<|==|!=) ", ln)
            if m and "localparam" not in ln:
                rep = {">": ">=", "<": "<=", "==": "!=", "!=": "=="}[m.group(1)]
                add(i, ln[:m.start(1)] + rep + ln[m.end(1):], "operator",
                    f"'{m.group(1)}' -> '{rep}'")
        # Reset and valid/handshake logic.
        if "if (rst)" in ln:
            add(i, ln.replace("if (rst)", "if (1'b0)", 1), "reset", "reset branch never taken")
        if "rst ? 1'b0 :" in ln:
            add(i, ln.replace("rst ? 1'b0 : ", ""), "reset", "valid bit not reset")
        if "assign in_ready = !rst && " in ln:
            add(i, ln.replace("!rst && ", ""), "handshake", "in_ready high in reset")
        if "if (in_valid) begin" in ln and "busy <= 1'b1" in lines[i + 1]:
            add(i, ln.replace("if (in_valid)", "if (1'b1)"), "handshake",
                "sample accepted without in_valid")
        if "wire accept = in_valid && in_ready;" in ln:
            add(i, ln.replace("in_valid && in_ready", "in_valid"), "handshake",
                "accept ignores in_ready")
        if "if (out_ready) out_valid <= 1'b0;" in ln:
            add(i, ln.replace("if (out_ready) ", ""), "handshake", "result dropped when not taken")
        if "&& out_valid && !out_ready" in ln:
            what = ("decode and product register not frozen while the last word waits"
                    if "wire stall" in ln else "last word does not wait for out_ready")
            add(i, ln.replace(" && out_valid && !out_ready", " && 1'b0"), "handshake", what)
        if "wire ob_push = " in ln:
            add(i, ln.replace("!(ob_empty && out_ready)", "!ob_empty"), "handshake",
                "buffer skipped when empty and not ready")
        if "ob_used <" in ln:
            add(i, ln.replace("ob_used <", "ob_used <="), "handshake", "one credit too many")
        if re.search(r"busy <= 1'b0; pc <= \d+'d0; out_valid <= 1'b0;", ln):
            add(i, ln.replace("busy <= 1'b0; ", "", 1), "reset", "busy not reset")
        m = re.search(r"cal_valid <= 1'b1;", ln)
        if m and "cal_w" in ln:
            add(i, ln.replace(" cal_valid <= 1'b1;", ""), "handshake", "cal_valid never raised")
    return out


# At most this many mutants of a kind per design (evenly spaced over the file); the rest of the
# catalogue is every site.
CAP = {"shift": 12, "operator": 16, "constant": 16, "table": 8}


def dead_constant(text, line):
    """The localparam a mutant changes when nothing else in the file names it (dead code)."""
    m = re.search(r"localparam [^=]*?(\w+) = ", line)
    if not m:
        return None
    names = re.findall(r"(\w+) = \d+'s?d\d+", line)
    for n in names:
        if len(re.findall(rf"\b{n}\b", text)) == 1:
            return n
    return None


def width_argument(kind, line):
    """A proof from the requantiser's parameters that a rounding or overflow mutant changes
    nothing: SH <= 0 drops no bits (no rounding); WO >= WI - SH + 1 holds every rounded value of
    a WI-bit input (no overflow, so every overflow mode agrees)."""
    m = re.search(r"\.WI\((\d+)\), \.SH\((-?\d+)\), \.WO\((\d+)\)", line)
    if not m:
        return None
    wi, sh, wo = (int(x) for x in m.groups())
    if kind == "rounding" and sh <= 0:
        return f"SH = {sh}: no bits are dropped, every rounding mode agrees"
    if kind == "overflow" and wo >= wi - max(sh, 0) + 1 and sh >= 0:
        return f"WO = {wo} >= WI - SH + 1 = {wi - sh + 1}: no value overflows"
    return None


def angle_tie_argument(kind, line, text):
    """A proof by exhaustion that a round-to-nearest mode change at the rounding of a CORDIC
    vectoring angle changes nothing: the angle is a sum of +-T_i over the vectoring table (it starts
    at 0), so its dropped bits are a residue of that sum mod 2^SH; when no choice of the signs
    (a superset of the reachable ones) gives the tie 2^(SH-1), the modes that differ only on ties
    agree on every input."""
    m = re.search(r"\.SH\((\d+)\), .*\.RND\((\d)\).*\.v\((\w+)\)", line)
    if kind != "rounding" or not m or int(m.group(2)) < 2 or RND_ALT[int(m.group(2))] < 2:
        return None  # (modes 0 and 1 truncate: they differ off ties too)
    sh, acc = int(m.group(1)), m.group(3)
    if re.fullmatch(r"z\d+", acc):  # pipelined: the unit's stage localparams
        table = [int(v) for v in re.findall(r"localparam signed \[\d+:0\] T\d+ = \d+'sd(\d+);",
                                            text)]
    elif acc == "Z" and re.search(r"Z <= \d+'sd0; F <= fpre;", text):  # serial: the vectoring words
        table = [int(v) for v in re.findall(r"T <= \d+'sd(\d+); it <= 1'b1; vec <= 1'b1;", text)]
    else:
        return None
    if not table or sh < 1:
        return None
    mod = 1 << sh
    residues = {0}
    for t in table:
        residues = {(r + t) % mod for r in residues} | {(r - t) % mod for r in residues}
    if mod // 2 in residues:
        return None
    return (f"the angle {acc} is a sum of +-T over {len(table)} table entries; no choice of signs "
            f"leaves the tie {mod // 2} in its low {sh} bits (all 2^{len(table)} tried), so the "
            f"round-to-nearest modes agree")


def first_octant_argument(kind, line, text):
    """The heading atan2 folds its input into the first octant (0 <= y0 <= x0: `lo`, `hi` of |x|,
    |y|), so after iteration 0 (y1 = y0 - x0 <= 0) the non-negative branch of iteration 1 runs only
    with y1 = 0, where every shift of y1 is 0: a changed shift of y1 there changes nothing."""
    if kind != "shift" or "lo = swp ? ax : ay" not in text:
        return None
    if not re.search(r"if \(!y1\[\d+\]\) begin x2 <= x1 \+ \(y1 >>> \d+\);", line):
        return None
    return ("first-octant input: y1 = y0 - x0 <= 0, so this branch runs only with y1 = 0, whose "
            "every shift is 0")


def late_iteration_argument(kind, line, new, text):
    """Late micro-rotations of the heading atan2 (first-octant input, x >= 0 and growing): with
    s_i = x_i >> i, |y_(i+1)| = ||y_i| - s_i|, so by induction from y_0 <= x_0 the bound
    |y_i| <= 2 s_i + i <= 2^(W-i) + i holds (x_i < 2^(W-1) in its W-bit register). When that is
    below 2^i, y_i >> i and y_i >> (i+1) are both 0 for y_i >= 0 and both -1 for y_i < 0: the x
    update's shift one more changes nothing in either branch, nor its sign in the y >= 0 branch
    (it adds 0)."""
    if kind not in ("shift", "operator") or "lo = swp ? ax : ay" not in text:
        return None
    m = re.search(r"(if \(!y\d+\[(\d+)\]\) begin|else begin) x\d+ <= x\d+ ([+-]) \(y\d+ >>> "
                  r"(\d+)\);", line)
    if not m:
        return None
    i = int(m.group(4))
    msb = re.search(r"if \(!y\d+\[(\d+)\]\)", text)
    w = int(m.group(2) or msb.group(1)) + 1
    nonneg = m.group(1).startswith("if")
    if kind == "operator" and not nonneg:
        return None  # (y < 0: y >> i = -1, so the flipped sign moves x by 2)
    if kind == "operator" and f"x{i + 1} <= x{i} {'-' if m.group(3) == '+' else '+'} (" not in new:
        return None
    bound = (1 << (w - i)) + i
    if bound > (1 << i) - 1:
        return None
    what = "shift + 1" if kind == "shift" else "sign flipped (y >= 0)"
    return (f"iteration {i}: |y_{i}| <= 2^{w - i} + {i} < 2^{i} (W = {w}), so y >> {i} and "
            f"y >> {i + 1} are both 0 or both -1: the x update's {what} adds the same")


def decode_freeze_argument(kind, line, new, text):
    """The serial design's `stall` wire freezes the decode and the product register while the
    last microcode word N waits for out_ready (for power: that word reads neither, and releases
    with pc_next = 0; see EQUIVALENT). Moving the freeze to word N - 1 (the constant mutant)
    only swaps the decoded word seen during word N for word N - 1's and holds the product
    register one clock early: equivalent when word N - 1 is no CORDIC step (no `it`), since word
    N reads neither and word N - 1 has already read its product."""
    m = re.search(r"wire stall = busy && pc == (\d+)'d(\d+) &&", line)
    if kind != "constant" or not m or f"pc == {m.group(1)}'d{int(m.group(2)) - 1} &&" not in new:
        return None
    prev = re.search(rf"{m.group(1)}'d{int(m.group(2)) - 1}: begin([^\n]*)end", text)
    if prev and "it <= 1'b1" in prev.group(1):
        return None
    return (f"the decode freeze moved to word {int(m.group(2)) - 1}, no CORDIC step: the last "
            "word reads neither the decoded operands nor the product register")


def constant_product(line, text):
    """(SH, WO, constant C, operand width WA) when the requantiser of `line` rounds a product
    `v = A * C` of a WA-bit signed operand and a positive localparam constant, else None."""
    m = re.search(r"\.SH\((\d+)\), \.WO\((\d+)\).*\.v\((\w+)\)", line)
    if not m:
        return None
    sh, wo, v = int(m.group(1)), int(m.group(2)), m.group(3)
    prod = re.search(rf"\b{v} = (\w+) \* (\w+)", text)
    if not prod:
        return None
    for a, c in (prod.groups(), prod.groups()[::-1]):
        const = re.search(rf"\b{c} = \d+'s?d(\d+)", text)
        width = re.search(rf"(?:reg|wire) signed \[(\d+):0\] [^;=]*?\b{a}\b", text)
        if const and width and int(const.group(1)) > 0:
            return sh, wo, int(const.group(1)), int(width.group(1)) + 1
    return None


def constant_product_tie_argument(kind, line, text):
    """A round-to-nearest mode changed to another one (they differ only on ties) where the
    rounded value is A * C, C a constant with t trailing zero bits: a tie, A C = 2^(SH-1) mod
    2^SH, needs A to be an odd multiple of 2^(SH-1-t), so when that exceeds every WA-bit value
    (SH - 1 - t > WA - 1) no input reaches a tie and the modes agree."""
    m = re.search(r"\.RND\((\d)\)", line)
    if kind != "rounding" or not m or int(m.group(1)) < 2 or RND_ALT[int(m.group(1))] < 2:
        return None
    cp = constant_product(line, text)
    if not cp or cp[0] < 1:
        return None
    sh, _, c, wa = cp
    t = (c & -c).bit_length() - 1
    if t < sh and sh - 1 - t <= wa - 1:
        return None
    return (f"the rounded value is a {wa}-bit operand times {c} = 2^{t} * odd: a tie in its low "
            f"{sh} bits needs an odd multiple of 2^{sh - 1 - t}, beyond {wa} bits, so the "
            "round-to-nearest modes agree")


def constant_product_fit_argument(kind, line, text):
    """An overflow mutant where the value is A * C, C a constant: |A C| <= 2^(WA-1) C, so the
    rounded value is at most (2^(WA-1) C >> SH) + 1; when that fits WO bits nothing overflows."""
    if kind != "overflow":
        return None
    cp = constant_product(line, text)
    if not cp:
        return None
    sh, wo, c, wa = cp
    bound = ((c << (wa - 1)) >> sh) + 1
    if bound > (1 << (wo - 1)) - 1:
        return None
    return (f"|{wa}-bit operand * {c}| >> {sh} is at most {bound} (rounded), inside {wo} bits: "
            "no value overflows")


def weak_compare_parity_argument(kind, fname, line, texts):
    """half_to_even -> half_away_from_zero at the serial heading magnitude, read only by the
    weak-field compare `m < T`. The magnitude is >= 0 (CORDIC vectoring x starts at max(|x|,
    |y|) and only grows), where the two modes differ only on a tie above an even q (q against
    q + 1); the compare tells them apart only for q = T - 1, which is odd when T is even. (Not
    for the pipelined unit: its mag_o port is compared by the block testbench.)"""
    m = re.search(r"\.RND\(6\).*\.y\((\w+)\)", line)
    if kind != "rounding" or not m or RND_ALT[6] != 4:
        return None
    name, text = m.group(1), texts[fname]
    readers = [ln for ln in text.split("\n") if re.search(rf"\b{name}\b", ln)
               and ln.strip() != line.strip() and not ln.strip().startswith("wire signed")]
    if len(readers) != 1:
        return None
    cmp = re.fullmatch(rf"\s*wire weak_w = {name} < \d+'s?d(\d+);", readers[0])
    if not cmp or int(cmp.group(1)) % 2 != 0:
        return None
    return (f"{name} is read only by the weak-field compare '< {cmp.group(1)}' (even): on a "
            "magnitude >= 0 the modes differ only on ties above an even q, and q = "
            f"{int(cmp.group(1)) - 1} is odd")


def magnitude_fit_argument(kind, line, text):
    """wrap -> saturate at the serial heading magnitude (read only by the weak-field compare):
    CORDIC vectoring of level fields of L bits gives K_n |(lx, ly)| <= 1.65 sqrt(2) 2^(L-1)
    (< 2.33 2^(L-1)) plus a few LSB of floor-shift error, which fits WO >= L + 2 bits (2^(L+1)):
    no value overflows."""
    m = re.search(r"\.WO\((\d+)\), .*\.OVF\(\d\)\) \w+ \(\.v\(X\), \.y\((\w+)\)", line)
    if kind != "overflow" or not m:
        return None
    wo, w = int(m.group(1)), m.group(2)
    level = re.search(r"reg signed \[(\d+):0\] lx, ly;", text)
    if not level or not re.search(rf"wire weak_w = {w} < \d+'s?d\d+;", text):
        return None
    lw = int(level.group(1)) + 1
    if wo < lw + 2:
        return None
    return (f"{w} is the vectoring magnitude of {lw}-bit level fields, below 1.65 sqrt(2) "
            f"2^{lw - 1} plus a few LSB, inside {wo} bits: no value overflows")


def accept_reset_argument(kind, line, text):
    """A valid bit whose next value is `accept` needs no reset: accept = in_valid && in_ready, and
    in_ready is low while rst is high, so it loads 0 in reset either way."""
    if kind != "reset" or not re.search(r"(\w+) <= rst \? 1'b0 : accept;", line):
        return None
    if "wire accept = in_valid && in_ready;" not in text or "assign in_ready = !rst && " not in text:
        return None
    return "its next value is accept, which is 0 while rst is high (in_ready = !rst && ...)"


def unused_module_argument(fname, texts):
    """A module file of the design that no other file instantiates (and not the top): nothing of
    it reaches a port, so every mutant in it is equivalent."""
    name = os.path.splitext(fname)[0]
    if name == "magfx_heading":
        return None
    if any(re.search(rf"\b{name}\b", t) for f, t in texts.items() if f != fname):
        return None
    return f"module {name} is instantiated nowhere in the design (dead module)"


def sample(ms):
    kept = []
    for kind in dict.fromkeys(m[3] for m in ms):
        of = [m for m in ms if m[3] == kind]
        cap = CAP.get(kind, len(of))
        if len(of) > cap:
            of = [of[(k * len(of)) // cap] for k in range(cap)]
        kept += of
    return sorted(kept, key=lambda m: (m[5:], m[0]))


def sets_of(args, spec):
    """The vector folders of one spec, cheapest killers first: (folder, extra plusargs)."""
    sets = []
    root = os.path.join(args.golden, spec)
    names = sorted(os.listdir(root)) if os.path.isdir(root) else []
    order = ["corners", "random"]  # (sweep adds nothing the others miss; left out for time)
    names.sort(key=lambda n: order.index(n) if n in order else len(order))
    for n in names:
        d = os.path.join(root, n)
        if n in order and os.path.exists(os.path.join(d, "heading.hex")):
            sets.append((d, []))
    sets = [(args.selfcheck_dir(spec, "directed"), []),
            (args.selfcheck_dir(spec, "directed-octant"), []),
            (args.selfcheck_dir(spec, "directed-saturate"), [])] + sets
    sets.append((args.selfcheck_dir(spec, "random"), []))
    sets.append((args.selfcheck_dir(spec, "random"), ["+stress=1", f"+seed={args.seed}"]))
    # Two more stress runs with the pipeline full (no idle source, no stalled sink): a valid bit
    # that misses its reset leaks a record only if one sits in it at a 1-clock reset, and the
    # seeded resets of the first run can fall while the deep stages are still empty.
    for k in (1, 2):
        sets.append((args.selfcheck_dir(spec, "random"),
                     ["+stress=1", f"+seed={args.seed + k}", "+gap=0", "+stall=0"]))
    return sets


def trace_disagrees(args, spec, arch, folder, trace):
    """The stress run's per-edge trace replayed into the rtl-model: a mutant that changes only
    the timing of in_ready or out_valid (data intact) fails here."""
    r = subprocess.run([args.trace_tool, spec, arch, folder, trace], capture_output=True,
                       text=True, timeout=1800)
    return r.returncode != 0


def records(folder):
    return records_of(folder, "heading")


def records_of(folder, stream):
    with open(os.path.join(folder, f"{stream}.hex")) as f:
        return sum(1 for ln in f if ln.strip() and not ln.startswith("//"))


def design_files(design_dir):
    """The synthesizable files of a generated design, in compile order (magfx_sources.f)."""
    with open(os.path.join(design_dir, "magfx_sources.f")) as f:
        return [ln.strip() for ln in f if ln.strip()]


def build(sim, work, design_dir, tag, top="tb_magfx_heading"):
    """Compiles the design with testbench `top`; returns the command that runs it. Verilator:
    -O0 and the generated C++ through ccache (only the mutated model's one translation unit
    misses; the runtime library hits), a 30-60 s build becomes a few seconds of CPU."""
    srcs = [os.path.join(design_dir, f) for f in design_files(design_dir)]
    srcs.append(os.path.join(design_dir, f"{top}.sv"))
    if sim == "iverilog":
        exe = os.path.join(work, f"{tag}-{top}.vvp")
        subprocess.run(["iverilog", "-g2012", "-s", top, "-o", exe] + srcs,
                       check=True, capture_output=True)
        return ["vvp", "-n", exe]
    mdir = os.path.join(work, f"obj-{tag}-{top}")
    shutil.rmtree(mdir, ignore_errors=True)
    cache = " OBJCACHE=ccache" if shutil.which("ccache") else ""
    subprocess.run(["verilator", "--binary", "-Wno-fatal", "-Wno-lint", "-Wno-style",
                    "--x-assign", "unique", "--x-initial", "unique", "--top-module",
                    top, "-Mdir", mdir, "-j", "2", "-MAKEFLAGS",
                    "OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0" + cache] + srcs,
                   check=True, capture_output=True)
    return [os.path.join(mdir, f"V{top}"), "+verilator+rand+reset+2"]


def block_sets_of(args, spec, arch):
    """Block sets for the pipelined units (cordic-atan2: the heading unit, whose magnitude port
    shows changes the weak-field compare hides; cordic-sincos; matvec), made with `magfx
    vectors` (256 records each); the serial design has no separate units."""
    if arch != "pipelined":
        return []
    out = []
    for block in ("cordic-atan2", "cordic-sincos", "matvec"):
        d = os.path.join(args.work, f"block-{spec}-{block}")
        if not os.path.isdir(d):
            subprocess.run([args.magfx, "vectors", "--spec", spec, "--scenario", block, "--count",
                            "256", "--seed", str(args.seed), "--out", d, "--no-rtl"],
                           check=True, capture_output=True)
        out.append((d, block))
    return out


def block_killer(cmd, block_sets):
    """The first block set whose run in the block testbench FAILs, or None."""
    for folder, block in block_sets:
        n = records_of(folder, "x" if block == "cordic-atan2" else
                       "angle" if block == "cordic-sincos" else "v_x")
        r = subprocess.run(cmd + [f"+n={n}", f"+block={block}", f"+vectors={folder}"],
                           capture_output=True, text=True, timeout=1800)
        verdict = next((ln for ln in r.stdout.splitlines() if ln.startswith(("PASS", "FAIL"))), "")
        if r.returncode != 0 or not verdict.startswith("PASS"):
            return os.path.basename(folder)
    return None


def killed_by(args, spec, arch, work, cmd, sets):
    """The first set (and mode) whose run FAILs, or None. A stress run is also replayed into the
    rtl-model (hdl_handshake_trace)."""
    for folder, extra in sets:
        trace = [f"+trace={os.path.join(work, 'stress.trace')}"] if extra else []
        r = subprocess.run(cmd + [f"+n={records(folder)}", f"+vectors={folder}"] + extra + trace,
                           capture_output=True, text=True, timeout=1800)
        verdict = next((ln for ln in r.stdout.splitlines() if ln.startswith(("PASS", "FAIL"))), "")
        tag = os.path.basename(folder) + (" " + " ".join(e.lstrip("+") for e in extra) if extra
                                          else "")
        if r.returncode != 0 or not verdict.startswith("PASS"):
            return tag
        if extra and trace_disagrees(args, spec, arch, folder, trace[0][len("+trace="):]):
            return tag + " trace (rtl-model)"
    return None


def equivalence(arch, kind, fname, desc, texts, line, new):
    """The argument that a mutant is equivalent, or None: listed in EQUIVALENT (by file and
    description), or mechanical."""
    text = texts[fname]
    dead = dead_constant(text, line)
    return (EQUIVALENT.get((arch, kind, fname, re.sub(r" \([\w.]+:\d+\)$", "", desc)))
            or constant_product_tie_argument(kind, line, text)
            or constant_product_fit_argument(kind, line, text)
            or weak_compare_parity_argument(kind, fname, line, texts)
            or magnitude_fit_argument(kind, line, text)
            or (f"{dead} is never used (dead localparam)" if dead else None)
            or width_argument(kind, line) or angle_tie_argument(kind, line, text)
            or first_octant_argument(kind, line, text)
            or late_iteration_argument(kind, line, new, text)
            or decode_freeze_argument(kind, line, new, text)
            or accept_reset_argument(kind, line, text))


def run_design(args, spec, arch, sim, report):
    work = os.path.join(args.work, f"{spec}-{arch}-{sim}")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    design = os.path.join(work, "design")
    subprocess.run([args.generator, spec, arch, design], check=True, capture_output=True)
    sets = sets_of(args, spec)
    blocks = block_sets_of(args, spec, arch)
    if (killed_by(args, spec, arch, work, build(sim, work, design, "orig"), sets) is not None
            or (blocks and block_killer(build(sim, work, design, "orig", "tb_magfx_blocks"),
                                        blocks))):
        sys.exit(f"mutate-hdl: the unmutated {spec} {arch} design fails in {sim}")
    texts, ms = {}, []
    for fname in design_files(design):
        if fname == "magfx_requant.v":  # the hand-written primitive: mutated at its instances
            continue
        texts[fname] = open(os.path.join(design, fname)).read()
        ms += [m + (fname,) for m in mutants(texts[fname], fname)]
    ms = sample(ms)
    if args.only:  # re-run chosen mutants (substring of the description)
        ms = [m for m in ms if any(o in m[4] for o in args.only)]
    if args.quick:  # the cheap subset: one mutant of each kind
        seen, sub = set(), []
        for m in ms:
            if m[3] not in seen:
                seen.add(m[3])
                sub.append(m)
        ms = sub
    mdir = os.path.join(work, "mutant")
    shutil.copytree(design, mdir)
    for n, (i, old, new, kind, desc, fname) in enumerate(ms):
        text = texts[fname]
        lines = text.split("\n")
        for other in texts:  # every other file unmutated
            shutil.copy(os.path.join(design, other), os.path.join(mdir, other))
        with open(os.path.join(mdir, fname), "w") as f:
            f.write("\n".join(lines[:i] + [new] + lines[i + 1:]))
        t0 = time.time()
        eq = (equivalence(arch, kind, fname, desc, texts, old, new)
              or unused_module_argument(fname, texts))
        if eq and not args.simulate_equivalent:
            by = None  # proven equivalent: not simulated (--simulate-equivalent runs them too)
        else:
            try:
                by = killed_by(args, spec, arch, work, build(sim, work, mdir, "mutant"), sets)
                if not by and blocks:  # (built only for a mutant the whole pipeline misses)
                    by = block_killer(build(sim, work, mdir, "mutant", "tb_magfx_blocks"), blocks)
            except subprocess.CalledProcessError:
                by = "compile error"
        if eq and by:
            print(f"  warning: {desc} is listed as equivalent but was killed by {by}")
        verdict = "killed" if by else ("equivalent" if eq else "SURVIVED")
        report.append((spec, arch, sim, kind, desc, verdict, by or eq or "", time.time() - t0))
        print(f"  {spec} {arch} {sim} [{n + 1}/{len(ms)}] {kind}: {desc}: {verdict}"
              f"{' by ' + by if by else ''}", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default="build/release")
    p.add_argument("--specs", default="default-16,low-power-12")
    p.add_argument("--archs", default="pipelined,serial")
    p.add_argument("--sims", default="iverilog,verilator")
    p.add_argument("--quick", action="store_true", help="one mutant of each kind (ctest)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--simulate-equivalent", action="store_true",
                   help="simulate the mutants proven equivalent too (they must survive)")
    p.add_argument("--only", action="append", default=[], metavar="TEXT",
                   help="only the mutants whose description contains TEXT (repeatable)")
    p.add_argument("--work", default=None)
    p.add_argument("--table", default=None, help="write the score table (markdown) here")
    p.add_argument("--list", default=None, metavar="FILE", help="print the mutants of FILE")
    args = p.parse_args()
    if args.list:
        for i, old, new, kind, desc in mutants(open(args.list).read(), os.path.basename(args.list)):
            print(f"{kind}: {desc}\n  - {old.strip()}\n  + {new.strip()}")
        return 0
    tools = os.path.join(args.build, "tests", "hdl")
    args.generator = os.path.join(tools, "hdl_generate")
    selfcheck = os.path.join(tools, "hdl_selfcheck_vectors")
    args.trace_tool = os.path.join(tools, "hdl_handshake_trace")
    args.magfx = os.path.join(args.build, "apps", "magfx")
    args.golden = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vectors",
                               "golden")
    args.work = args.work or os.path.join(args.build, "mutate-hdl")
    os.makedirs(args.work, exist_ok=True)
    made = {}

    def selfcheck_dir(spec, kind):
        if (spec, kind) not in made:
            d = os.path.join(args.work, f"{kind}-{spec}")
            extra = [] if kind == "random" else [kind]
            count = "200" if args.quick else "400"
            subprocess.run([selfcheck, spec, count, "1", d] + extra, check=True,
                           capture_output=True)
            made[(spec, kind)] = d
        return made[(spec, kind)]

    args.selfcheck_dir = selfcheck_dir
    report = []
    for spec in args.specs.split(","):
        for arch in args.archs.split(","):
            for sim in args.sims.split(","):
                run_design(args, spec, arch, sim, report)
    rows = {}
    for spec, arch, sim, kind, desc, verdict, by, _ in report:
        r = rows.setdefault((spec, arch, sim), {"killed": 0, "equivalent": 0, "SURVIVED": 0})
        r[verdict] += 1
    table = ["| spec | arch | simulator | mutants | killed | proven equivalent | survived |",
             "|---|---|---|---:|---:|---:|---:|"]
    for (spec, arch, sim), r in rows.items():
        table.append(f"| `{spec}` | {arch} | {sim} | {sum(r.values())} | {r['killed']} | "
                     f"{r['equivalent']} | {r['SURVIVED']} |")
    print("\n".join(table))
    for spec, arch, sim, kind, desc, verdict, by, _ in report:
        if verdict == "SURVIVED":
            print(f"survivor: {spec} {arch} {sim} {kind}: {desc}")
    if args.table:
        with open(args.table, "w") as f:
            f.write("\n".join(table) + "\n")
    return 1 if any(v == "SURVIVED" for *_, v, _b, _t in report) else 0


if __name__ == "__main__":
    sys.exit(main())
