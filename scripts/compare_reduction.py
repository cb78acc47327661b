#!/usr/bin/env python3
"""Compares two vbi_simulate CSVs of one scenario, e.g. the full 3D model (a) against a reduced
one (b): for each sensor, the peak |displacement| and |velocity| over the passage and the
dominant free-decay frequency of its velocity after the passage, (b) relative to (a).

    compare_reduction.py FULL.csv REDUCED.csv [--free-decay 12] [--sensors A2 midspan_1]

The passage ends `--free-decay` seconds before the last row (a run with `duration: auto` ends
free_decay after the last wheel has left the bridge), or at `--passage-end` seconds. The
frequency is the highest peak of the Hann-windowed spectrum of the velocity after the passage
(zero-padded eight times, the peak refined by a parabola through the log magnitudes of its bin
and its two neighbours), within `--band`.
"""
import argparse
import sys

import numpy as np


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def dominant_hz(t, x, band):
    dt = float(np.median(np.diff(t)))
    x = (x - x.mean()) * np.hanning(len(x))
    n = 8 * len(x)
    mag = np.abs(np.fft.rfft(x, n))
    f = np.fft.rfftfreq(n, dt)
    inside = np.where((f >= band[0]) & (f <= band[1]))[0]
    k = inside[np.argmax(mag[inside])]
    if 0 < k < len(mag) - 1:
        a, b, c = np.log(mag[k - 1:k + 2] + 1e-300)
        denom = a - 2 * b + c
        offset = 0.5 * (a - c) / denom if denom != 0 else 0.0
        return f[k] + offset * (f[1] - f[0])
    return f[k]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("full", help="reference CSV (a)")
    p.add_argument("reduced", help="compared CSV (b)")
    p.add_argument("--free-decay", type=float, default=12.0,
                   help="s of free decay at the end of both runs (default 12)")
    p.add_argument("--passage-end", type=float, default=None,
                   help="s: the last wheel leaves the bridge (overrides --free-decay)")
    p.add_argument("--sensors", nargs="+", default=["A2", "midspan_1", "midspan_3"])
    p.add_argument("--band", nargs=2, type=float, default=[1.0, 30.0], metavar=("F0", "F1"),
                   help="Hz: where the free-decay peak is looked for (default 1 30)")
    args = p.parse_args()
    a, b = read_csv(args.full), read_csv(args.reduced)
    t_a, t_b = a["t"], b["t"]
    if len(t_a) != len(t_b) or np.max(np.abs(t_a - t_b)) > 1e-9:
        sys.exit("the two CSVs do not have the same time rows (same scenario, dt and duration?)")
    end = args.passage_end if args.passage_end is not None else t_a[-1] - args.free_decay
    passage = t_a <= end + 1e-12
    after = t_a > end
    if after.sum() < 16:
        sys.exit("fewer than 16 rows after the passage end %.4f s: no free decay to analyse" % end)
    print("passage: t <= %.4f s (%d rows); free decay: %.4f to %.4f s" %
          (end, passage.sum(), t_a[after][0], t_a[-1]))
    print("| sensor | quantity | (a) | (b) | (b)/(a) - 1 |")
    print("|---|---|---|---|---|")
    for s in args.sensors:
        for q, unit in (("velocity", "m/s"), ("displacement", "m")):
            key = "%s.%s" % (s, q)
            if key not in a or key not in b:
                sys.exit("no column %s in both CSVs" % key)
            pa = np.max(np.abs(a[key][passage]))
            pb = np.max(np.abs(b[key][passage]))
            print("| %s | peak %s over the passage (%s) | %.4e | %.4e | %+.2f %% |" %
                  (s, q, unit, pa, pb, 100.0 * (pb / pa - 1.0)))
        key = s + ".velocity"
        fa = dominant_hz(t_a[after], a[key][after], args.band)
        fb = dominant_hz(t_b[after], b[key][after], args.band)
        print("| %s | free-decay frequency (Hz) | %.4f | %.4f | %+.3f %% |" %
              (s, fa, fb, 100.0 * (fb / fa - 1.0)))


if __name__ == "__main__":
    main()
