#!/usr/bin/env python3
"""Check and time aerostab's eigen step against LAPACK through NumPy.

    aerostab analyze cases/baseline.json --wind 10 --set tether.elements=100 \
        --json /tmp/a.json --export-matrix /tmp/a.npy
    python3 bench/eigen_numpy.py /tmp/a.npy /tmp/a.json
    aerostab bench cases/baseline.json --elements 100     # faer's times, same blocks

Reads the exported state matrix and its state names, splits it into the longitudinal and
lateral blocks with the sidecar's indices, computes eigenvalues and eigenvectors with
numpy.linalg.eig (LAPACK dgeev), times them, and compares the eigenvalues with the ones in
aerostab's JSON report (each matched to its nearest). Not part of `cargo test`.
"""
import json
import sys
import time

import numpy as np


def best_time(f, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(npy, report):
    a = np.load(npy)
    meta = json.load(open(npy[: -len(".npy")] + ".states.json"))
    rep = json.load(open(report))
    blocks = {b["name"]: b for b in rep["blocks"]}  # `blocks` is a list with names (issue 13)
    print(f"A: {a.shape[0]}×{a.shape[1]} at U = {meta['wind_speed']} m/s; numpy {np.__version__}")
    for block in ("longitudinal", "lateral"):
        idx = meta[block]
        b = a[np.ix_(idx, idx)]
        t = best_time(lambda: np.linalg.eig(b))
        ours = np.array([complex(re, im) for re, im in blocks[block]["eigenvalues"]])
        theirs = np.linalg.eigvals(b)
        worst = max(np.min(np.abs(theirs - l)) for l in ours)
        scale = np.max(np.abs(theirs))
        print(f"{block:>12}: {len(idx)} states, numpy eig {1e3 * t:.2f} ms, "
              f"max |λ_aerostab − λ_lapack| = {worst:.2e} ({worst / scale:.1e} of max |λ|)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
