#!/usr/bin/env python3
"""The best the DRFT form can do on a DEM map: zeta0 and lambda fitted to maximise cell agreement.

Every candidate medium is a base medium (default: the generic Li 2013 shape,
data/media/generic_li2013.json) with zeta0_kgpm3 and lambda replaced. Each is scored by running
`drft map` on the DEM map's grid at one gravity (data/configs/drft_on_dem_grid.json, Earth by
default) and `drft compare` against the DEM map: the score is the number of cells decided in both
maps that agree (ties broken toward the median max-depth ratio closest to 1). A log-spaced grid
search over zeta0 x lambda is followed by two local 5 x 5 refinements. This is a ceiling: the
medium is fitted to the very map it is judged on, so it separates what calibration misses from what
the DRFT form cannot represent (docs/validation.md section 5).

usage: tools/fit_dem_map_medium.py [--drft build/drft] [--dem data/dem_maps/paper] [--gravity earth]
                                   [--out out/dem_map_fit.json] [--quick]
"""
import argparse
import datetime
import json
import math
import os
import tempfile

import medium_search

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    return medium_search.run(cmd, "fit_dem_map_medium")


def medium_with(base, zeta0, lam):
    return medium_search.medium_with(base, zeta0, lam, "dem_map_fit")


def evaluate(args, base, zeta0, lam, work, log):
    out, cmp_dir = os.path.join(work, "map"), os.path.join(work, "cmp")
    run([args.drft, "map", os.path.join(ROOT, "data/configs/drft_on_dem_grid.json"), "-o", out, "-q",
         "--no-pictures", "--no-html", "--set", 'gravity=["%s"]' % args.gravity,
         "--set", "medium=" + json.dumps(medium_with(base, zeta0, lam)), "--threads", str(args.threads)])
    run([args.drft, "compare", args.dem, out, "-o", cmp_dir, "-q", "--no-pictures"])
    s = json.load(open(os.path.join(cmp_dir, "compare.json")))["all"]
    ratio = s["max_depth_ratio"]["median"]
    row = {"zeta0_kgpm3": zeta0, "lambda": lam, "agreeing": s["agreeing"], "decided_in_both": s["decided_in_both"],
           "agreement": s["agreement"], "max_depth_ratio_median": ratio,
           "confusion": s["confusion"]["counts"]}
    log.append(row)
    print("  zeta0 %9.4g  lambda %6.3g  agreement %5.1f %% (%d of %d)  depth ratio %s" %
          (zeta0, lam, 100 * s["agreement"], s["agreeing"], s["decided_in_both"],
           "none" if ratio is None else "%.3f" % ratio), flush=True)
    return row


def key(r):
    ratio = r["max_depth_ratio_median"]
    return (r["agreeing"], -abs(math.log(ratio)) if ratio else -1e9)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--drft", default=os.path.join(ROOT, "build", "drft"))
    ap.add_argument("--dem", default=os.path.join(ROOT, "data", "dem_maps", "paper"), help="DEM map directory")
    ap.add_argument("--gravity", default="earth", help="the gravity of the DEM map to fit (a preset name)")
    ap.add_argument("--base", default=os.path.join(ROOT, "data", "media", "generic_li2013.json"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "dem_map_fit.json"))
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--quick", action="store_true", help="smaller search (for a smoke test)")
    args = ap.parse_args()

    base = json.load(open(args.base))
    n1 = 4 if args.quick else 9
    zetas, lams = medium_search.logspace(1e3, 1e6, n1), medium_search.logspace(0.25, 16.0, n1)
    log = []
    with tempfile.TemporaryDirectory(prefix="drft-demfit-") as work:
        print("stage 1: %d x %d log grid, zeta0 in [1e3, 1e6] kg/m^3, lambda in [0.25, 16]" % (n1, n1))
        best = medium_search.grid_then_refine(lambda z, lam: evaluate(args, base, z, lam, work, log),
                                              lambda rows: max(rows, key=key), zetas, lams,
                                              0 if args.quick else 2, log)
    medium = medium_with(base, float("%.4g" % best["zeta0_kgpm3"]), float("%.4g" % best["lambda"]))
    medium["description"] = ("The base medium's shape with zeta0 and lambda fitted to the cells of the DEM map %s "
                             "(%s): a ceiling for the DRFT form, not a calibration (tools/fit_dem_map_medium.py)."
                             % (os.path.relpath(args.dem, ROOT), args.gravity))
    medium["provenance"] = {
        "base": os.path.relpath(args.base, ROOT),
        "method": "grid search over log(zeta0) x log(lambda), then two local 5 x 5 refinements; score: cells decided "
                  "in both maps that agree (drft compare), tie-break median max-depth ratio closest to 1",
        "best": best,
        "search": [[float("%.5g" % r["zeta0_kgpm3"]), float("%.5g" % r["lambda"]), r["agreeing"],
                    r["decided_in_both"]] for r in log],
        "search_columns": ["zeta0_kgpm3", "lambda", "agreeing", "decided_in_both"],
        "generated_by": "tools/fit_dem_map_medium.py" + (" --quick" if args.quick else ""),
        "generated_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "drft_version": run([args.drft, "--version"]).strip(),
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(medium, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.out)
    print("best: zeta0 %.4g kg/m^3, lambda %.4g: agreement %.1f %% (%d of %d decided cells); wrote %s" %
          (best["zeta0_kgpm3"], best["lambda"], 100 * best["agreement"], best["agreeing"], best["decided_in_both"],
           args.out))


if __name__ == "__main__":
    main()
