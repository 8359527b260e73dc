#!/usr/bin/env python3
"""Reference predictions of scikit-learn's GaussianProcessRegressor for the GP tests and
benchmarks. Usage:
  sklearn_gp.py predict TRAIN.csv TEST.csv PARAMS.json OUT.csv   (fixed hyperparameters)
  sklearn_gp.py bench   TRAIN.csv TEST.csv OUT.json               (trained, timed)
CSV rows: features..., target (test target ignored). PARAMS: length_scales, sf2, sn2.
Targets are centred by the training mean, as the C++ GP does."""
import json
import sys
import time

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel


def load(path):
    a = np.loadtxt(path, delimiter=",", ndmin=2)
    return a[:, :-1], a[:, -1]


def main():
    mode = sys.argv[1]
    xtr, ytr = load(sys.argv[2])
    xte, yte = load(sys.argv[3])
    mu = ytr.mean()
    if mode == "predict":
        p = json.load(open(sys.argv[4]))
        k = ConstantKernel(p["sf2"], "fixed") * RBF(np.array(p["length_scales"]), "fixed") + \
            WhiteKernel(p["sn2"], "fixed")
        gp = GaussianProcessRegressor(kernel=k, optimizer=None, alpha=0.0, normalize_y=False)
        gp.fit(xtr, ytr - mu)
        m, s = gp.predict(xte, return_std=True)
        np.savetxt(sys.argv[5], np.column_stack([m + mu, s]), delimiter=",", fmt="%.17g")
    else:
        d = xtr.shape[1]
        k = ConstantKernel(1.0, (1e-3, 1e3)) * RBF(np.ones(d), (1e-3, 1e3)) + \
            WhiteKernel(1e-2, (1e-8, 1.0))
        t0 = time.perf_counter()
        gp = GaussianProcessRegressor(kernel=k, normalize_y=True, n_restarts_optimizer=2,
                                      random_state=1)
        gp.fit(xtr, ytr)
        t1 = time.perf_counter()
        m, s = gp.predict(xte, return_std=True)
        t2 = time.perf_counter()
        # Per-prediction latency measured one query at a time, as a planner would ask.
        lat = []
        for i in range(min(200, len(xte))):
            a = time.perf_counter()
            gp.predict(xte[i:i + 1], return_std=True)
            lat.append(time.perf_counter() - a)
        json.dump({"train_seconds": t1 - t0, "batch_seconds": t2 - t1,
                   "median_single_seconds": float(np.median(lat)),
                   "mean": m.tolist(), "std": s.tolist()}, open(sys.argv[4], "w"))


if __name__ == "__main__":
    main()
