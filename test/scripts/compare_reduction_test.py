#!/usr/bin/env python3
"""scripts/compare_reduction.py on two synthetic runs whose answers are known: (b) peaks 1.5 %
above (a) in velocity and 2 % below in displacement over the passage, and decays at 4.53 Hz
against 4.49 Hz (+0.891 %); CSVs with different time rows are refused."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

repo = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(repo, "scripts", "compare_reduction.py")


def write(path, t, passage_end, scale_v, scale_d, f_hz):
    v = np.where(t <= passage_end, scale_v * np.sin(2 * np.pi * 0.7 * t),
                 0.2 * np.exp(-0.3 * (t - passage_end)) *
                 np.sin(2 * np.pi * f_hz * (t - passage_end)))
    d = np.where(t <= passage_end, -scale_d * np.sin(np.pi * t / passage_end) ** 2, 0.0)
    np.savetxt(path, np.column_stack([t, d, v]), delimiter=",",
               header="t,A2.displacement,A2.velocity", comments="")


def run(a, b, *extra):
    return subprocess.run([sys.executable, script, a, b, "--sensors", "A2", "--free-decay", "6"]
                          + list(extra), capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    t = np.arange(0, 10.0 + 1e-9, 1e-3)
    a, b, c = (os.path.join(d, n) for n in ("a.csv", "b.csv", "c.csv"))
    write(a, t, 4.0, 1.0, 1.0, 4.49)
    write(b, t, 4.0, 1.015, 0.98, 4.53)
    out = run(a, b)
    assert out.returncode == 0, out.stderr
    rows = dict(re.findall(r"\| A2 \| (peak velocity|peak displacement|free-decay)[^|]*\|"
                           r"[^|]*\|[^|]*\| ([+-][0-9.]+) % \|", out.stdout))
    assert rows.get("peak velocity") == "+1.50", out.stdout
    assert rows.get("peak displacement") == "-2.00", out.stdout
    assert abs(float(rows["free-decay"]) - 100 * (4.53 / 4.49 - 1)) < 0.02, out.stdout
    write(c, t[:-5], 4.0, 1.0, 1.0, 4.49)
    refused = run(a, c)
    assert refused.returncode != 0 and "same time rows" in refused.stderr, refused
print("compare_reduction_test: peaks and the free-decay frequency as built; unequal rows refused")
