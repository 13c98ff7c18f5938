#!/usr/bin/env python3
"""The outside reference of bench_mppi: one MPPI-IBVS control step in plain numpy.

The same step as BM_MppiIbvsPaperProfile in bench/firmware/bench_mppi.cpp:
MPPI-IBVS, CASE #0 (L_hat at the predicted pixels and depths, the depths by
the 3D point model), the paper's sampler (Table I: K samples around the plan,
fixed temperature lambda = 100 px^2, nu = 1000, Sigma_u read as standard
deviations with R = lambda/2 / Sigma_u), the whole-trajectory weights, the
9-period Savitzky-Golay smoothing, at task #113 towards oPc1*. What a numpy
user would write: float32 arrays of K lanes, a Python loop over the T
horizon steps, the noise stored (T x 6 x K) so that one pass suffices.

One process, one thread (the BLAS thread variables are set to 1 before
numpy loads). Prints the minimum and the median of the timed steps.
  python3 bench/peers/numpy_mppi_ibvs.py [--samples 2000] [--horizon 175] [--reps 7]
Debian: apt-get install python3-numpy (run it with /usr/bin/python3).
"""
import argparse
import json
import os
import time

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"
import numpy as np  # noqa: E402

F32 = np.float32
# The paper's camera [px] and scene [m] (docs/protocol.md).
FU, FV, U0, V0, WIDTH, HEIGHT = 840.0, 840.0, 320.0, 240.0, 640.0, 480.0
OBJECT = np.array([[-0.1, -0.1, 0.0], [0.1, -0.1, 0.0], [0.1, 0.1, 0.0], [-0.1, 0.1, 0.0]])
DT, LAMBDA, NU, Q_WEIGHT, C1 = 0.02, 100.0, 1000.0, 2.5, 1e7
SIGMA_U = np.array([0.02, 0.01, 0.01, 0.02, 0.02, 0.01])  # Table I
SG9 = np.array([-21, 14, 39, 54, 59, 54, 39, 14, -21], dtype=np.float64) / 231.0


def rotation_thetau(tu_deg):
    tu = np.radians(tu_deg)
    th = np.linalg.norm(tu)
    if th < 1e-12:
        return np.eye(3)
    k = tu / th
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(th) * kx + (1 - np.cos(th)) * kx @ kx


def features(t, tu_deg):
    """Pixels (4 x 2) and depths (4) of the object seen from the camera pose oPc."""
    R, t = rotation_thetau(tu_deg), np.asarray(t)
    c_p = (OBJECT - t) @ R  # R^T (P - t) per row
    z = c_p[:, 2]
    return np.stack([U0 + FU * c_p[:, 0] / z, V0 + FV * c_p[:, 1] / z], axis=1), z


class NumpyMppiIbvs:
    def __init__(self, K, T, seed=1):
        self.K, self.T = K, T
        self.rng = np.random.default_rng(seed)
        self.U = np.zeros((T, 6), dtype=F32)
        self.applied = np.zeros((4, 6), dtype=F32)  # the last 4 commands, oldest first
        self.s_star, _ = features([0, 0, -0.75], [0, 0, 0])
        self.sigma = SIGMA_U.astype(F32)
        self.r = (0.5 * LAMBDA / SIGMA_U).astype(F32)

    def rollout_costs(self, uv, z, noise):
        """S_k [px^2 s] of every sample: running cost and control cost, dt-weighted."""
        K, dt = self.K, F32(DT)
        u = np.repeat(uv[:, 0:1].astype(F32), K, axis=1)  # 4 x K
        v = np.repeat(uv[:, 1:2].astype(F32), K, axis=1)
        Z = np.repeat(z[:, None].astype(F32), K, axis=1)
        su, sv = self.s_star[:, 0:1].astype(F32), self.s_star[:, 1:2].astype(F32)
        S = np.zeros(K, dtype=F32)
        k_quad = F32(0.5 * (1.0 - 1.0 / NU))
        for t in range(self.T):
            d = noise[t]  # 6 x K
            m = self.U[t][:, None]
            vx, vy, vz, wx, wy, wz = m + d
            ub, vb = u - F32(U0), v - F32(V0)
            iz = F32(1) / Z
            du = -FU * iz * vx + ub * iz * vz + ub * vb / FV * wx - (FU + ub * ub / FU) * wy + FU / FV * vb * wz
            dv = -FV * iz * vy + vb * iz * vz + (FV + vb * vb / FV) * wx - ub * vb / FU * wy - FV / FU * ub * wz
            dz = -vz - wx * (vb / FV * Z) + wy * (ub / FU * Z)
            u += du.astype(F32) * dt
            v += dv.astype(F32) * dt
            Z += dz.astype(F32) * dt
            q = Q_WEIGHT * (np.square(u - su).sum(0) + np.square(v - sv).sum(0))
            out = ((u < 0) | (u > WIDTH) | (v < 0) | (v > HEIGHT) | (Z <= 0)).any(0)
            ctrl = (self.r[:, None] * (k_quad * d * d + m * d + F32(0.5) * m * m)).sum(0)
            S += dt * (q + C1 * out + ctrl).astype(F32)
        return S

    def step(self, uv, z):
        """One control step from the measured pixels uv (4 x 2) and depths z (4): the twist u_0."""
        noise = self.rng.standard_normal((self.T, 6, self.K), dtype=F32) * self.sigma[None, :, None]
        S = self.rollout_costs(uv, z, noise)
        w = np.exp(-(S - S.min()) / F32(LAMBDA))
        self.U += np.einsum("tjk,k->tj", noise, w) / w.sum()
        padded = np.concatenate([self.applied, self.U, np.repeat(self.U[-1:], 4, axis=0)])
        for j in range(6):  # the quadratic fit over 9 periods, centred
            self.U[:, j] = np.convolve(padded[:, j], SG9[::-1], mode="valid")
        u0 = self.U[0].copy()
        self.applied = np.concatenate([self.applied[1:], u0[None]])
        self.U = np.concatenate([self.U[1:], np.zeros((1, 6), dtype=F32)])
        return u0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--horizon", type=int, default=175)
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--json", help="write the figures to this file")
    a = ap.parse_args()
    uv, z = features([0.44, -0.23, -1.35], [10.95, -20.48, -50.15])  # task #113
    ctl = NumpyMppiIbvs(a.samples, a.horizon)
    ctl.step(uv, z)  # warm-up
    times = []
    for _ in range(a.reps):
        t0 = time.perf_counter()
        v = ctl.step(uv, z)
        times.append(time.perf_counter() - t0)
    times.sort()
    res = {"samples": a.samples, "horizon": a.horizon, "reps": a.reps, "min_ms": 1e3 * times[0],
           "median_ms": 1e3 * times[len(times) // 2], "numpy": np.__version__,
           "last_command": [float(x) for x in v]}
    print(json.dumps(res))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f)


if __name__ == "__main__":
    main()
