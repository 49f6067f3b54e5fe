"""Time SciPy's Lyapunov solver on an exported gust-response system and compare the rms.

Usage: aerostab response CASE --wind U --export-matrix a.npy --json a.json
       python3 bench/lyapunov_scipy.py a        (needs numpy, scipy)
"""
import json
import sys
import time

import numpy as np
import scipy.linalg as sl

prefix = sys.argv[1]
A = np.load(prefix + ".aug.npy")
B = np.load(prefix + ".b.npy")
C = np.load(prefix + ".c.npy")
meta = json.load(open(prefix + ".response.json"))
W = np.array(meta["W"])
Q = B @ W @ B.T
runs = []
for _ in range(7):
    t = time.perf_counter()
    P = sl.solve_continuous_lyapunov(A, -Q)
    runs.append(time.perf_counter() - t)
rms = np.sqrt(np.diag(C @ P @ C.T))
worst = max(abs(o["rms"] - r) / r for o, r in zip(meta["outputs"], rms) if r > 0)
print(f"states {A.shape[0]}: scipy solve_continuous_lyapunov median {1e3 * sorted(runs)[3]:.2f} ms")
print(f"largest relative rms difference against aerostab: {worst:.1e}")
