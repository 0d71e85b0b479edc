#!/usr/bin/env python3
"""Time Pinocchio's RNEA, CRBA and FK + J from Python on the states of the reference vectors.

The same arms and the same 200 states per arm as `cargo bench -p fuzzymap-chain` (read from
crates/chain/tests/data). Each figure is the wall time of one Python call (pin.rnea, pin.crba,
and pin.computeFrameJacobian(LOCAL_WORLD_ALIGNED) + pin.updateFramePlacement of the tool - the
bench's `fk_jacobian` is one call of ours doing both), median over `--repeats` passes over the 200
states: an upper bound on Pinocchio's C++ time (it includes the Python binding's overhead).

Usage (Pinocchio 4.1 in a virtual environment):
    python3 -m venv /tmp/pinvenv && /tmp/pinvenv/bin/pip install pin==4.1.0
    /tmp/pinvenv/bin/python crates/chain/scripts/pinocchio_bench.py [--repeats 20]
"""

import argparse
import csv
import pathlib
import statistics
import time

import numpy as np
import pinocchio as pin

DATA = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data"

# name, URDF, tool frame, locked joints (at 0), CSV: as tests/common.rs.
ARMS = [
    ("planar3", "planar3.urdf", "tool", [], "planar3_dynamics.csv"),
    ("ur5", "ur5_robot.urdf", "tool0", [], "ur5_dynamics.csv"),
    ("ur5_arm3", "ur5_robot.urdf", "tool0", ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"],
     "ur5_arm3_dynamics.csv"),
    ("panda", "panda.urdf", "panda_hand", ["panda_finger_joint1", "panda_finger_joint2"],
     "panda_dynamics.csv"),
    ("so100", "so100.urdf", "jaw", [], "so100_dynamics.csv"),
    ("so100_arm3", "so100.urdf", "jaw", ["wrist_flex", "wrist_roll", "gripper"],
     "so100_arm3_dynamics.csv"),
]


def load(urdf, locked):
    model = pin.buildModelFromUrdf(str(DATA / urdf))
    if locked:
        ids = [model.getJointId(name) for name in locked]
        model = pin.buildReducedModel(model, ids, pin.neutral(model))
    return model


def states(csv_name, n):
    with open(DATA / csv_name) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    pick = lambda r, p: np.array([float(r[f"{p}{i}"]) for i in range(n)])
    return [(pick(r, "q"), pick(r, "v"), pick(r, "a")) for r in rows]


def check(model, data, fk_jacobian, csv_name, state):
    """The timed calls give the reference values on the first state (else the timing is moot)."""
    with open(DATA / csv_name) as f:
        row = next(csv.DictReader(line for line in f if not line.startswith("#")))
    n = model.nv
    q, v, a = state
    tau = pin.rnea(model, data, q, v, a)
    assert np.allclose(tau, [float(row[f"tau{i}"]) for i in range(n)], rtol=0, atol=1e-9)
    placement, j = fk_jacobian(q, v, a)
    j_ref = [[float(row[f"J{r}{c}"]) for c in range(n)] for r in range(6)]
    assert np.allclose(j, j_ref, rtol=0, atol=1e-12)
    p_ref = [float(row[k]) for k in ("px", "py", "pz")]
    assert np.allclose(placement.translation, p_ref, rtol=0, atol=1e-12)


def per_call(fn, xs, repeats):
    """Median over passes of (pass time / len(xs)), in ns."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        for x in xs:
            fn(*x)
        times.append((time.perf_counter_ns() - t0) / len(xs))
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    print(f"pinocchio {pin.__version__}; ns per Python call, median of {args.repeats} passes "
          "over 200 states")
    print(f"{'arm':<12}{'n':>3}{'rnea':>10}{'crba':>10}{'fk_jacobian':>13}")
    for name, urdf, tool, locked, csv_name in ARMS:
        model = load(urdf, locked)
        data = model.createData()
        frame = model.getFrameId(tool)
        xs = states(csv_name, model.nv)
        rnea = per_call(lambda q, v, a: pin.rnea(model, data, q, v, a), xs, args.repeats)
        crba = per_call(lambda q, v, a: pin.crba(model, data, q), xs, args.repeats)

        def fk_jacobian(q, v, a):
            j = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)
            return pin.updateFramePlacement(model, data, frame), j

        check(model, data, fk_jacobian, csv_name, xs[0])

        fkj = per_call(fk_jacobian, xs, args.repeats)
        print(f"{name:<12}{model.nv:>3}{rnea:>10.0f}{crba:>10.0f}{fkj:>13.0f}")


if __name__ == "__main__":
    main()
