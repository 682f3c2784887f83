#!/usr/bin/env python3
"""A DUT mutant for the scoreboard test: one output bit of magfx_heading inverted.

  flip_output_bit.py DESIGN.v PORT BIT

Rewrites DESIGN.v in place: inside module magfx_heading, the output PORT is renamed PORT__m and
PORT becomes `PORT__m ^ (1 << BIT)`, so exactly one bit of one output is wrong in every sample.
Works for `output wire` and `output reg` ports of any range (both architectures)."""
import re
import sys


def main() -> int:
    path, port, bit = sys.argv[1], sys.argv[2], int(sys.argv[3])
    text = open(path, encoding="utf-8").read()
    start = text.find("module magfx_heading (")
    if start < 0:
        sys.exit(f"{path}: no module magfx_heading")
    header_end = text.index(");", start) + 2
    body_end = text.index("endmodule", header_end)
    header, body = text[start:header_end], text[header_end:body_end]
    decl = re.compile(r"output\s+(wire|reg)\s+(signed\s+)?(\[[^\]]+\]\s*)?" + re.escape(port) + r"\b")
    m = decl.search(header)
    if m is None:
        sys.exit(f"{path}: module magfx_heading has no output port '{port}'")
    kind, signed, width = m.group(1), m.group(2) or "", m.group(3) or ""
    header = header[: m.start()] + f"output wire {signed}{width}{port}" + header[m.end():]
    body = re.sub(r"\b" + re.escape(port) + r"\b", port + "__m", body)
    body = (f"\n  {kind} {signed}{width}{port}__m;  // mutant: bit {bit} of {port} inverted\n"
            f"  assign {port} = {port}__m ^ ({len_of(width)}'d1 << {bit});" + body)
    open(path, "w", encoding="utf-8").write(text[:start] + header + body + text[body_end:])
    return 0


def len_of(width: str) -> int:
    """Bits of a `[hi:lo]` range (1 for a scalar)."""
    m = re.match(r"\[\s*(\d+)\s*:\s*(\d+)\s*\]", width.strip())
    return abs(int(m.group(1)) - int(m.group(2))) + 1 if m else 1


if __name__ == "__main__":
    sys.exit(main())
