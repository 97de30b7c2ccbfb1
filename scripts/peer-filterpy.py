#!/usr/bin/env python3
"""Times the peer: filterpy's Kalman filter plus its RTS smoother on the problem of
benches/trajectory.rs (6-state constant velocity, 39 600 position fixes: an hour of a 10 Hz
RTK receiver and a 1 Hz phone on a 500 m circle at 10 m/s). Prints fixes per second.

Usage: python3 scripts/peer-filterpy.py   (needs `pip install filterpy numpy`)
"""
import time

import numpy as np
from filterpy.kalman import KalmanFilter

rng = np.random.default_rng(1)
t_rtk = np.arange(36000) / 10.0
t_phone = np.arange(3600) * 1.0
t = np.concatenate([t_rtk, t_phone])
sigma = np.concatenate([np.full(t_rtk.size, 0.02), np.full(t_phone.size, 2.0)])
order = np.argsort(t, kind="stable")
t, sigma = t[order], sigma[order]
a = t * 10.0 / 500.0
truth = np.stack([500 * np.sin(a), 500 * (1 - np.cos(a)), np.zeros_like(a)], axis=1)
z = truth + sigma[:, None] * rng.uniform(-1, 1, truth.shape)

q = 4.0  # the car model's horizontal PSD, m^2/s^3
dts = np.diff(t, prepend=t[0])
Fs, Qs, Rs = [], [], []
for dt in dts:
    F = np.eye(6)
    F[0:3, 3:6] = np.eye(3) * dt
    Q = np.zeros((6, 6))
    for i in range(3):
        Q[i, i] = q * dt**3 / 3
        Q[i, i + 3] = Q[i + 3, i] = q * dt**2 / 2
        Q[i + 3, i + 3] = q * dt
    Fs.append(F)
    Qs.append(Q)
for s in sigma:
    Rs.append(np.diag([s * s, s * s, 4 * s * s]))

kf = KalmanFilter(dim_x=6, dim_z=3)
kf.H = np.hstack([np.eye(3), np.zeros((3, 3))])
kf.x = np.concatenate([z[0], np.zeros(3)])
kf.P = np.diag([1, 1, 1, 900, 900, 900.0])

best = float("inf")
for _ in range(3):
    start = time.perf_counter()
    mu, cov, _, _ = kf.batch_filter(z, Fs=Fs, Qs=Qs, Rs=Rs)
    xs, ps, _, _ = kf.rts_smoother(mu, cov, Fs=Fs, Qs=Qs)
    best = min(best, time.perf_counter() - start)
print(f"filterpy {__import__('filterpy').__version__}: {z.shape[0]} fixes in {best:.3f} s = {z.shape[0] / best / 1e3:.1f} k fixes/s (filter + RTS smoother, best of 3)")
