#!/usr/bin/env python3
"""Reference vectors of Pinocchio's Coriolis matrix: C(q, q̇) w for the six reference arms.

For the first 20 states (q, v) of each arm's reference CSV in crates/chain/tests/data and a
vector w (the state's `a` column, so w is neither q̇ nor zero), writes
crates/chain/tests/data/<arm>_coriolis.csv with columns q*, v*, w*, Cw* where
Cw = pin.computeCoriolisMatrix(model, data, q, v) @ w, and Cv* = C(q, v) v (equal to
nle − g: a self-check of the file).

Usage (Pinocchio 4.1 in a virtual environment):
    python3 -m venv /tmp/pinvenv && /tmp/pinvenv/bin/pip install pin==4.1.0
    /tmp/pinvenv/bin/python crates/chain/scripts/pinocchio_coriolis.py
"""

import csv
import pathlib

import numpy as np
import pinocchio as pin

from pinocchio_bench import ARMS, DATA, load, states

STATES = 20


def main():
    for name, urdf, tool, locked, csv_name in ARMS:
        model = load(urdf, locked)
        data = model.createData()
        n = model.nv
        rows = []
        for q, v, w in states(csv_name, n)[:STATES]:
            c = pin.computeCoriolisMatrix(model, data, q, v)
            cv = c @ v
            nle = pin.nonLinearEffects(model, data, q, v)
            g = pin.computeGeneralizedGravity(model, data, q)
            assert np.allclose(cv, nle - g, rtol=0, atol=1e-10), name
            rows.append([*q, *v, *w, *(c @ w), *cv])
        header = [f"{p}{i}" for p in ("q", "v", "w", "Cw", "Cv") for i in range(n)]
        out = DATA / f"{name}_coriolis.csv"
        with open(out, "w", newline="") as f:
            f.write(
                f"# {name}: Pinocchio {pin.__version__}, urdf {urdf}, tool frame {tool}, "
                f"locked {locked}; states = the first {STATES} rows of {csv_name} (w = its a "
                "column); Cw = computeCoriolisMatrix(q, v) @ w, Cv = the same with v; "
                "written by crates/chain/scripts/pinocchio_coriolis.py\n"
            )
            writer = csv.writer(f, lineterminator="\n")
            writer.writerow(header)
            for r in rows:
                writer.writerow([repr(float(x)) for x in r])
        print(f"wrote {out} ({len(rows)} states, n = {n})")


if __name__ == "__main__":
    main()
