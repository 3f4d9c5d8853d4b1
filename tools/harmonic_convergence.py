#!/usr/bin/python3
"""Harmonic amplitudes of a sensor signal over successive windows.

Reads an fdem sensors.csv and prints, for windows [t1 - width, t1) that end at
every `step` seconds, the amplitudes A_k of the k-th harmonic of the column.
With a window holding a whole number of cycles, A_k is the rectangular-window
DFT amplitude at k f, 2/N |sum x_n exp(-i 2 pi k f t_n)|: the same value as
fdem's spectrum.csv at that bin (SPEC 1.6). Used to find the shortest run
whose harmonics have converged (cases/paper/README.md).

usage: tools/harmonic_convergence.py sensors.csv [--column sensor.vy]
       [--fundamental 1e5] [--width 1e-3] [--step 1e-3] [--harmonics 3]
"""
import argparse
import sys

import numpy as np


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("--column", default="sensor.vy")
    p.add_argument("--fundamental", type=float, default=1e5)
    p.add_argument("--width", type=float, default=1e-3)
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--harmonics", type=int, default=3)
    a = p.parse_args()
    with open(a.csv) as f:
        header = f.readline().strip().split(",")
    if a.column not in header:
        print(f"{a.csv}: no column '{a.column}' (has {', '.join(header)})", file=sys.stderr)
        return 2
    data = np.loadtxt(a.csv, delimiter=",", skiprows=1, usecols=(0, header.index(a.column)), ndmin=2)
    t, x = data[:, 0], data[:, 1]
    ks = range(1, a.harmonics + 1)
    print("t_end_s " + " ".join(f"A{k}" for k in ks) + " " + " ".join(f"A{k}/A1" for k in ks if k > 1))
    end = a.width
    while end <= t[-1] + 1.01 * (t[1] - t[0]):
        sel = (t >= end - a.width - 1e-12) & (t < end - 1e-12)
        amps = [2.0 / sel.sum() * abs(np.sum(x[sel] * np.exp(-2j * np.pi * k * a.fundamental * t[sel])))
                for k in ks]
        print(f"{end:.4e} " + " ".join(f"{v:.4e}" for v in amps) + " "
              + " ".join(f"{v / amps[0]:.4e}" for v in amps[1:]))
        end += a.step
    return 0


if __name__ == "__main__":
    sys.exit(main())
