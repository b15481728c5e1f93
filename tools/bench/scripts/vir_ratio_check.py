#!/usr/bin/env python3
"""VIR against MVR in one penumbra-bench run: fails when VIR's RMSE exceeds
MAX_RATIO x MVR's (same scene, V and R) or when VIR leaves holes (texels the
rasterized reference covers that VIR's maps leave empty).

    python3 tools/bench/scripts/vir_ratio_check.py BENCH_OUT/results.json \
        [--vir vir_hybrid] [--mvr mvr] [--max-rmse-ratio 1.05]

CI runs it on the quick scene (tests/bench/CMakeLists.txt: bench_vir_ratio);
times are not checked, only the error ratio and the holes.
"""
import argparse
import json
import sys


def check(rows, vir="vir_hybrid", mvr="mvr", max_ratio=1.05):
    """Returns (lines, failures): one line per VIR row, and what failed."""
    by_key = {(r["scene"], r["views"], r["res"]): r for r in rows if r["technique"] == mvr}
    lines, failures = [], []
    vir_rows = [r for r in rows if r["technique"] == vir]
    if not vir_rows:
        failures.append(f"no {vir} rows")
    for r in vir_rows:
        key = (r["scene"], r["views"], r["res"])
        name = f"{key[0]} V{key[1]} R{key[2]}"
        base = by_key.get(key)
        if base is None:
            failures.append(f"{name}: no {mvr} row to compare with")
            continue
        if r.get("rmse") is None or base.get("rmse") is None:
            failures.append(f"{name}: RMSE not measured (run without --no-ground-truth)")
            continue
        holes = r.get("extra", {}).get("holes")
        if holes is None:
            failures.append(f"{name}: holes not measured (run without --no-holes)")
            continue
        ratio = r["rmse"] / base["rmse"] if base["rmse"] > 0 else float("inf")
        lines.append(f"{name}: {vir} RMSE {r['rmse']:.5f}, {mvr} {base['rmse']:.5f}, ratio {ratio:.3f}, "
                     f"holes {holes:.0f}")
        if ratio > max_ratio:
            failures.append(f"{name}: RMSE ratio {ratio:.3f} > {max_ratio}")
        if holes > 0:
            failures.append(f"{name}: {holes:.0f} holes")
    return lines, failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results")
    parser.add_argument("--vir", default="vir_hybrid")
    parser.add_argument("--mvr", default="mvr")
    parser.add_argument("--max-rmse-ratio", type=float, default=1.05)
    args = parser.parse_args()
    with open(args.results) as f:
        data = json.load(f)
    rows = data["rows"] if isinstance(data, dict) else data
    lines, failures = check(rows, args.vir, args.mvr, args.max_rmse_ratio)
    for line in lines:
        print(line)
    for failure in failures:
        print("vir_ratio_check: FAIL " + failure, file=sys.stderr)
    print("vir_ratio_check: " + ("failed" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
