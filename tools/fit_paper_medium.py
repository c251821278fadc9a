#!/usr/bin/env python3
"""Search zeta0 and lambda (generic Li 2013 shape) for a DRFT map with the seed paper's features.

The paper's DRFT map (seed_paper.tex L127, L232) shows:
  F1 layout: ricochet toward the lower right (high Fr, low angle), full-stop in the upper left,
     roll-out between them;
  F2 the ricochet boundary meets the highest Fr (24.87) between 45 and 50 deg;
  F3 along the lowest angle (20 deg) full-stop gives way (to roll-out or ricochet) between Fr 5 and 10
     (the "horizontal intercept of the roll-out boundary region");
  F4 the 45 deg / Fr 24.87 example is a ricochet.
Every candidate medium is the generic medium (data/media/generic_li2013.json) with zeta0_kgpm3 and
lambda replaced; it is scored by running `drft map` at Earth gravity on a search grid (the map is
gravity-independent by construction) and `drft run` on the paper's example. The score is a sum of
distances outside the targets (0 = every feature met) plus a small tie-break toward the paper's
roll-out-to-ricochet ratio (~0.33, whose meaning the paper leaves open). A log-spaced grid search is
followed by local refinement around the best point. The result, with the whole search as
provenance, is written as a medium file.

usage: tools/fit_paper_medium.py [--drft build/drft] [--out data/media/paper_fit.json] [--quick]
"""
import argparse
import datetime
import json
import math
import os
import tempfile

import medium_search

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FR_MIN, FR_MAX, ANGLE_MIN, ANGLE_MAX = 3.553, 24.87, 20.0, 70.0
TARGET_RATIO = 0.336  # mean of the paper's 31.5 / 32.9 / 36.4 %, as a tie-break only


def medium_with(base, zeta0, lam):
    return medium_search.medium_with(base, zeta0, lam, "paper_fit")


def run(cmd):
    return medium_search.run(cmd, "fit_paper_medium")


def features(args, medium, work):
    """Map features of one medium on the search grid (Earth), and the example's outcome."""
    med = json.dumps(medium)
    out = os.path.join(work, "map")
    run([args.drft, "map", os.path.join(ROOT, "data/configs/paper_map.json"), "-o", out, "-q", "--no-pictures",
         "--set", 'gravity=["earth"]', "--set", "medium=" + med,
         "--set", "map.froude.count=%d" % args.froude_count, "--set", "map.angle_deg.count=%d" % args.angle_count,
         "--set", "map.refine.mode=adaptive", "--set", "map.refine.coarse_step=4",
         "--threads", str(args.threads)])
    g = json.load(open(os.path.join(out, "map.json")))["gravities"][0]
    ex = os.path.join(work, "example")
    run([args.drft, "run", os.path.join(ROOT, "data/configs/paper_example.json"), "-o", ex, "-q",
         "--set", "medium=" + med, "--set", "output.trajectory=false"])
    s = json.load(open(os.path.join(ex, "summary.json")))
    return measure(g, s["outcome"], s["max_depth_over_radius"])


def diagonal(c):
    """Position along the lower-right direction: +1 at (Fr max, 20 deg), -1 at (Fr min, 70 deg)."""
    return (c["froude"] - FR_MIN) / (FR_MAX - FR_MIN) - (c["angle_deg"] - ANGLE_MIN) / (ANGLE_MAX - ANGLE_MIN)


def measure(g, example_outcome, example_depth):
    i = g["intercepts"]
    ric = i["ricochet_end_at_max_froude_angle_deg"]
    fs = i["full_stop_end_at_min_angle_froude"]
    cent = g["centroids"]
    diag = {k: (diagonal(v) if v else None) for k, v in cent.items()}
    return {
        "ricochet_boundary_at_max_froude_deg": ric["at"] if ric else None,
        "full_stop_end_at_min_angle_froude": fs["at"] if fs else None,
        "full_stop_gives_way_to": fs["to"] if fs else None,
        "centroid_diagonal": diag,
        "centroids": cent,
        "area_fractions": g["area_fractions"],
        "roll_out_to_ricochet": g["roll_out_to_ricochet_area_ratio"],
        "roll_out_share": g["roll_out_share_of_roll_out_and_ricochet"],
        "example_45deg_fr24.87": example_outcome,
        "example_max_depth_over_radius": example_depth,
    }


def outside(v, lo, hi):
    return max(lo - v, 0.0, v - hi)


def score(f):
    parts = {}
    a = f["ricochet_boundary_at_max_froude_deg"]
    parts["F2"] = 30.0 if a is None else outside(a, 45.0, 50.0)
    fr = f["full_stop_end_at_min_angle_froude"]
    parts["F3"] = 10.0 if fr is None else 2.0 * outside(fr, 5.0, 10.0)
    d = f["centroid_diagonal"]
    if None in (d["ricochet"], d["roll_out"], d["full_stop"]):
        parts["F1"] = 10.0
    else:
        parts["F1"] = 10.0 * (max(0.0, d["roll_out"] - d["ricochet"]) + max(0.0, d["full_stop"] - d["roll_out"]))
    parts["F4"] = 0.0 if f["example_45deg_fr24.87"] == "ricochet" else 5.0
    ratio = f["roll_out_to_ricochet"]
    parts["ratio_tiebreak"] = 1.0 if ratio is None else min(1.0, 0.5 * abs(ratio - TARGET_RATIO))
    return sum(parts.values()), parts


def evaluate(args, base, zeta0, lam, work, log):
    f = features(args, medium_with(base, zeta0, lam), work)
    total, parts = score(f)
    row = {"zeta0_kgpm3": zeta0, "lambda": lam, "score": round(total, 4),
           "score_parts": {k: round(v, 4) for k, v in parts.items()}, "features": f}
    log.append(row)
    print("  zeta0 %9.4g  lambda %6.3g  score %7.3f  ric@Fr24.87 %s deg  full-stop@20deg ends %s  example %s" %
          (zeta0, lam, total, fmt(f["ricochet_boundary_at_max_froude_deg"]),
           fmt(f["full_stop_end_at_min_angle_froude"]), f["example_45deg_fr24.87"]), flush=True)
    return row


def compact(r):
    f = r["features"]
    rnd = lambda v: None if v is None else round(v, 4)
    return [float("%.5g" % r["zeta0_kgpm3"]), float("%.5g" % r["lambda"]), r["score"],
            rnd(f["ricochet_boundary_at_max_froude_deg"]), rnd(f["full_stop_end_at_min_angle_froude"]),
            f["example_45deg_fr24.87"], rnd(f["roll_out_to_ricochet"])]


def fmt(v):
    return "none" if v is None else "%.2f" % v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--drft", default=os.path.join(ROOT, "build", "drft"))
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "media", "paper_fit.json"))
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--froude-count", type=int, default=25)
    ap.add_argument("--angle-count", type=int, default=51)
    ap.add_argument("--quick", action="store_true", help="smaller search (for a smoke test)")
    args = ap.parse_args()

    base = json.load(open(os.path.join(ROOT, "data", "media", "generic_li2013.json")))
    n1 = 4 if args.quick else 8
    zetas, lams = medium_search.logspace(3e4, 1e6, n1), medium_search.logspace(0.5, 16.0, n1)
    log = []
    with tempfile.TemporaryDirectory(prefix="drft-fit-") as work:
        print("stage 1: %d x %d log grid, zeta0 in [3e4, 1e6] kg/m^3, lambda in [0.5, 16]" % (n1, n1))
        best = medium_search.grid_then_refine(lambda z, lam: evaluate(args, base, z, lam, work, log),
                                              lambda rows: min(rows, key=lambda r: r["score"]),
                                              zetas, lams, 0 if args.quick else 2, log)
    zeta0, lam = best["zeta0_kgpm3"], best["lambda"]
    zeta0, lam = float("%.4g" % zeta0), float("%.4g" % lam)
    medium = medium_with(base, zeta0, lam)
    medium["description"] = ("Generic Li 2013 RFT shape with zeta0 and lambda chosen so that the DRFT behaviour map "
                             "shows the seed paper's features (tools/fit_paper_medium.py); bulk density 2000 kg/m^3.")
    medium["provenance"] = {
        "shape": base["provenance"]["shape"],
        "bulk_density": base["provenance"]["bulk_density"],
        "method": ("grid search over log(zeta0) x log(lambda) then two local 5 x 5 refinements; each candidate scored "
                   "on a %d-angle x %d-Fr Earth map (adaptive, coarse step 4) plus drft run on the 45 deg / Fr 24.87 "
                   "example; score = distance outside each feature's target, 0 = all met; tie-break |roll-out/"
                   "ricochet area ratio - %.3f|" % (args.angle_count, args.froude_count, TARGET_RATIO)),
        "targets": {
            "F1_layout": "ricochet centroid furthest toward (high Fr, low angle), full-stop furthest toward (low Fr, "
                         "high angle), roll-out between (seed_paper.tex L127)",
            "F2_ricochet_boundary_at_fr_24.87_deg": [45, 50],
            "F3_full_stop_end_at_20deg_froude": [5, 10],
            "F4_example_45deg_fr24.87": "ricochet (seed_paper.tex L232)",
        },
        "best": best,
        "search_columns": ["zeta0_kgpm3", "lambda", "score", "ricochet_boundary_at_max_froude_deg",
                           "full_stop_end_at_min_angle_froude", "example_45deg_fr24.87", "roll_out_to_ricochet"],
        "search": [compact(r) for r in log],
        "generated_by": "tools/fit_paper_medium.py" + (" --quick" if args.quick else ""),
        "generated_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "drft_version": run([args.drft, "--version"]).strip(),
        "dimensionless_groups": "Pi_q = zeta0 R^2 / m and Pi_i = lambda rho R^2 / m with R = 8.08 mm, 2500 kg/m^3 disc: "
                                "Pi_q = %.4g, Pi_i = %.4g" % (zeta0 / (2500 * math.pi), lam * 2000 / (2500 * math.pi)),
    }
    with open(args.out + ".tmp", "w") as fh:
        json.dump(medium, fh, indent=2)
        fh.write("\n")
    os.replace(args.out + ".tmp", args.out)
    print("best: zeta0 %.4g kg/m^3, lambda %.4g, score %.3f %s -> %s" %
          (zeta0, lam, best["score"], best["score_parts"], args.out))


if __name__ == "__main__":
    main()
