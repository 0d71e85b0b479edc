#!/usr/bin/env python3
"""Per RK4 step: fuzzymap's plant against MuJoCo's mj_step (RK4 integrator), same arm.

Both integrate the arm of Table 1 (scara2_mujoco.xml beside this script: RK4, 1e-4 s,
armature j kr^2, damping mu) from q0 = IK(p_d(0)) at rest under a constant joint torque.

  MuJoCo:    mujoco.mj_step(model, data, nstep=N) (the loop runs in C, no Python per step),
             best of --repeat timings of N steps.
  fuzzymap:  the criterion bench `plant/rk4_step` of crates/sim/benches/closed_loop.rs (one
             Plant::rk4_step, the paper's plant), run by this script with cargo.

Usage (from the repository root; mujoco from the package index in a venv):
  python3 -m venv .venv && .venv/bin/pip install mujoco
  .venv/bin/python crates/sim/scripts/mujoco_step_speed.py [--steps 200000] [--repeat 5]
"""

import argparse
import pathlib
import re
import subprocess
import time

import mujoco

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
Q0 = (-0.501598, 1.352261)  # IK(p_d(0)) on the q2 > 0 branch (spec/experiment.md)
TAU = (2.0, 1.0)  # N m, held constant


def mujoco_ns_per_step(steps, repeat):
    model = mujoco.MjModel.from_xml_path(str(HERE / "scara2_mujoco.xml"))
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    data = mujoco.MjData(model)
    best = float("inf")
    for _ in range(repeat):
        mujoco.mj_resetData(model, data)
        data.qpos[:] = Q0
        data.ctrl[:] = TAU
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        best = min(best, time.perf_counter() - t0)
    return best / steps * 1e9, mujoco.__version__


def fuzzymap_ns_per_step():
    out = subprocess.run(
        ["cargo", "bench", "-p", "fuzzymap-sim", "--bench", "closed_loop", "--",
         "plant/rk4_step", "--output-format", "bencher"],
        cwd=ROOT, check=True, capture_output=True, text=True).stdout
    m = re.search(r"plant/rk4_step\s+\.\.\.\s+bench:\s+([\d,]+(?:\.\d+)?) ns/iter", out)
    if not m:
        raise SystemExit("no `plant/rk4_step` line in the bench output:\n" + out)
    return float(m.group(1).replace(",", ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200_000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    mj, version = mujoco_ns_per_step(a.steps, a.repeat)
    fm = fuzzymap_ns_per_step()
    print(f"MuJoCo {version} mj_step (RK4): {mj:.1f} ns/step (best of {a.repeat} x {a.steps} steps)")
    print(f"fuzzymap Plant::rk4_step:      {fm:.1f} ns/step (criterion)")
    print(f"ratio: fuzzymap is {mj / fm:.1f}x faster per RK4 step")


if __name__ == "__main__":
    main()
