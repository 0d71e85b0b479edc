#!/usr/bin/env python3
"""Largest relative change between two `fuzzymap reproduce` summaries (or any two JSON files).

    python3 crates/sim/scripts/summary_diff.py OLD/summary.json NEW/summary.json [--top N]

Walks both documents in parallel; for every number present in both prints nothing unless it
changed, then the N largest relative changes |new - old| / max(|old|, |new|) with their paths,
the count of bit-identical and changed numbers, and the largest relative change. Strings and
structure that differ are listed too (they should not). Issue 12, item 5: the plant's RK4
stages changed in their rounding, and this measures what that did to the reported metrics.
"""
import json
import sys


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out["structure"].append(f"{path}/{k}")
            else:
                walk(a[k], b[k], f"{path}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out["structure"].append(f"{path} (length {len(a)} vs {len(b)})")
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", out)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if a == b:
            out["same"] += 1
        else:
            rel = abs(b - a) / max(abs(a), abs(b))
            out["changed"].append((rel, path, a, b))
    elif a != b:
        out["structure"].append(f"{path}: {a!r} vs {b!r}")


def main():
    args = sys.argv[1:]
    top = 10
    if "--top" in args:
        i = args.index("--top")
        top = int(args[i + 1])
        del args[i : i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    with open(args[0]) as f:
        old = json.load(f)
    with open(args[1]) as f:
        new = json.load(f)
    out = {"same": 0, "changed": [], "structure": []}
    walk(old, new, "", out)
    out["changed"].sort(reverse=True)
    for rel, path, a, b in out["changed"][:top]:
        print(f"{rel:.3e}  {path}: {a!r} -> {b!r}")
    for s in out["structure"]:
        print(f"differs: {s}")
    largest = out["changed"][0][0] if out["changed"] else 0.0
    print(f"{out['same']} numbers bit-identical, {len(out['changed'])} changed, "
          f"largest relative change {largest:.3e}")


if __name__ == "__main__":
    main()
