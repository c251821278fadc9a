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

With --coefficients the nine generic coefficients of Li, Zhang & Goldman (Science 339:1408, 2013:
A00, A10, B11, B01, B-11 of alpha_z and C11, C01, C-11, D10 of alpha_x) are fitted as well, with zeta0
and lambda, starting from --start (default: the zeta0 x lambda optimum, data/media/dem_map_fit_earth.json).
The z coefficients stay normalised (A00 + A10 + B11 + B01 + B-11 = 1, so zeta0 = alpha0_z(0, 90 deg)).
The score is discrete, so the search is derivative-free: coordinate pattern searches with halving steps
from the start, from the best of a random sample of the whole box, and from perturbations of the best
(CoefficientSearch). --quick is one coarse pattern search from the start (a test, under a minute).

usage: tools/fit_dem_map_medium.py [--drft build/drft] [--dem data/dem_maps/paper] [--gravity earth]
                                   [--out out/dem_map_fit.json] [--quick]
       tools/fit_dem_map_medium.py --coefficients [--start data/media/dem_map_fit_earth.json] [--quick]
                                   [--out out/dem_map_fit_coefficients.json] [--max-maps 5000] [--seed 1]
"""
import argparse
import datetime
import json
import math
import os
import random
import sys
import tempfile
import time

import medium_search

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    return medium_search.run(cmd, "fit_dem_map_medium")


def medium_with(base, zeta0, lam):
    return medium_search.medium_with(base, zeta0, lam, "dem_map_fit")


def score_medium(args, medium, work):
    """drft map of `medium` on the DEM grid at args.gravity, compared with the DEM map: the overall summary."""
    out, cmp_dir = os.path.join(work, "map"), os.path.join(work, "cmp")
    run([args.drft, "map", os.path.join(ROOT, "data/configs/drft_on_dem_grid.json"), "-o", out, "-q",
         "--no-pictures", "--no-html", "--set", 'gravity=["%s"]' % args.gravity,
         "--set", "medium=" + json.dumps(medium), "--threads", str(args.threads)])
    run([args.drft, "compare", args.dem, out, "-o", cmp_dir, "-q", "--no-pictures"])
    return json.load(open(os.path.join(cmp_dir, "compare.json")))["all"]


def summary_row(s):
    return {"agreeing": s["agreeing"], "decided_in_both": s["decided_in_both"], "agreement": s["agreement"],
            "max_depth_ratio_median": s["max_depth_ratio"]["median"], "confusion": s["confusion"]["counts"]}


def evaluate(args, base, zeta0, lam, work, log):
    s = score_medium(args, medium_with(base, zeta0, lam), work)
    row = {"zeta0_kgpm3": zeta0, "lambda": lam}
    row.update(summary_row(s))
    ratio = row["max_depth_ratio_median"]
    log.append(row)
    print("  zeta0 %9.4g  lambda %6.3g  agreement %5.1f %% (%d of %d)  depth ratio %s" %
          (zeta0, lam, 100 * s["agreement"], s["agreeing"], s["decided_in_both"],
           "none" if ratio is None else "%.3f" % ratio), flush=True)
    return row


def key(r):
    ratio = r["max_depth_ratio_median"]
    return (r["agreeing"], -abs(math.log(ratio)) if ratio else -1e9)


# --coefficients: the nine Li 2013 coefficients, zeta0 and lambda. The z coefficients are kept
# normalised, A00 + A10 + B11 + B01 + B-11 = 1, so that zeta0 = alpha0_z(0, 90 deg) as in Li, Zhang &
# Goldman (2013) and docs/physics.md: alpha is zeta0 times the coefficients, so a common factor of the
# nine is zeta0's and the normalisation removes that redundant direction.
Z_KEYS = ["A00", "A10", "B11", "B01", "B-11"]
X_KEYS = ["C11", "C01", "C-11", "D10"]
COEF_KEYS = Z_KEYS + X_KEYS
PARAMS = ["zeta0_kgpm3", "lambda"] + COEF_KEYS
COEF_BOUND = 1.0  # |coefficient| after the normalisation (the generic set's largest is 0.358)
GENERIC = {"A00": 0.206, "A10": 0.169, "B11": 0.212, "B01": 0.358, "B-11": 0.055,
           "C11": -0.124, "C01": 0.253, "C-11": 0.007, "D10": 0.088}


def canonical(zeta0, lam, coef):
    """The state normalised (z coefficients summing to 1, zeta0 rescaled) and rounded to the precision the
    medium file is written with, so that the medium evaluated is the medium written; None outside the bounds."""
    s = sum(coef[k] for k in Z_KEYS)
    if s < 0.1 or not (zeta0 > 0 and lam > 0):
        return None
    c = {k: round(coef[k] / s, 4) + 0.0 for k in COEF_KEYS}
    c["A00"] = round(1.0 - sum(c[k] for k in Z_KEYS[1:]), 4) + 0.0
    if any(abs(v) > COEF_BOUND for v in c.values()):
        return None
    return {"zeta0_kgpm3": float("%.5g" % (zeta0 * s)), "lambda": float("%.5g" % lam), "coefficients": c}


def moved(state, name, sign, step_c, step_log):
    z, lam, c = state["zeta0_kgpm3"], state["lambda"], dict(state["coefficients"])
    if name == "zeta0_kgpm3":
        z *= math.exp(sign * step_log)
    elif name == "lambda":
        lam *= math.exp(sign * step_log)
    else:
        c[name] += sign * step_c
    return canonical(z, lam, c)


def perturbed(state, rng, sigma_c, sigma_log):
    c = {k: v + rng.gauss(0.0, sigma_c) for k, v in state["coefficients"].items()}
    return canonical(state["zeta0_kgpm3"] * math.exp(rng.gauss(0.0, sigma_log)),
                     state["lambda"] * math.exp(rng.gauss(0.0, sigma_log)), c)


def ckey(r):
    """Agreeing cells first, then the median max-depth ratio nearest 1 (to 0.1 %, so that the search does not
    wander over a plateau of equal agreement chasing the fourth digit of a median)."""
    ratio = r["max_depth_ratio_median"]
    return (r["agreeing"], -round(abs(math.log(ratio)), 3) if ratio else -1e9)


class Budget(Exception):
    pass


class CoefficientSearch:
    """Derivative-free search of a discrete objective: coordinate pattern searches (each of the 11 parameters
    moved by +- a step, the best improving move taken and repeated along its direction while it improves, the
    steps halved when no move improves) from the start, from the best of a random sample of the whole box,
    and from perturbations of the best. Every evaluated state is cached."""

    def __init__(self, args, start_medium, work):
        self.args, self.start_medium, self.work = args, start_medium, work
        self.cache, self.maps, self.path = {}, 0, []
        self.best = None
        self.sample_histogram = None

    def medium(self, state):
        m = json.loads(json.dumps(self.start_medium))
        m["name"] = "dem_map_fit_coefficients"
        m["alpha"] = {"model": "fourier", "zeta0_kgpm3": state["zeta0_kgpm3"],
                      "coefficients": dict(state["coefficients"])}
        m["lambda"] = state["lambda"]
        return m

    def evaluate(self, state):
        k = json.dumps(state, sort_keys=True)
        if k in self.cache:
            return self.cache[k]
        if self.maps >= self.args.max_maps:
            raise Budget()
        self.maps += 1
        row = {"state": state}
        row.update(summary_row(score_medium(self.args, self.medium(state), self.work)))
        self.cache[k] = row
        if self.best is None or ckey(row) > ckey(self.best):
            self.best = row
            self.path.append([self.maps, row["agreeing"], row["decided_in_both"], row["max_depth_ratio_median"]])
            ratio = row["max_depth_ratio_median"]
            print("  map %5d: agreement %5.1f %% (%d of %d), depth ratio %s, zeta0 %.5g, lambda %.5g" %
                  (self.maps, 100 * row["agreement"], row["agreeing"], row["decided_in_both"],
                   "none" if ratio is None else "%.3f" % ratio, state["zeta0_kgpm3"], state["lambda"]), flush=True)
        return row

    def pattern(self, row, step_c, step_log, min_step_c, rng):
        """Poll all 22 moves (each parameter +- its step), take the best if it improves and repeat it while it
        pays; halve the steps when none improves, down to min_step_c."""
        while step_c >= min_step_c * (1 - 1e-9):
            dirs = [(n, s) for n in PARAMS for s in (1, -1)]
            rng.shuffle(dirs)  # order of equal keys
            polled = []
            for name, sign in dirs:
                cand = moved(row["state"], name, sign, step_c, step_log)
                if cand is not None:
                    polled.append((self.evaluate(cand), name, sign))
            top = max(polled, key=lambda p: ckey(p[0]), default=None)
            if top is None or ckey(top[0]) <= ckey(row):
                step_c, step_log = step_c / 2, step_log / 2
                continue
            row, name, sign = top
            while True:  # keep going along the winning move while it pays
                cand = moved(row["state"], name, sign, step_c, step_log)
                r = self.evaluate(cand) if cand else None
                if r is None or ckey(r) <= ckey(row):
                    break
                row = r
        return row

    def plateau(self, row, steps=20):
        """How far each parameter alone can move from `row` (the others fixed, the z coefficients renormalised)
        with the agreeing cells unchanged: {parameter: [lowest, highest]} of its value in the normalised medium,
        in steps of 0.05 (coefficients) or x 1.25 (zeta0, lambda), at most `steps` each way."""
        out = {}
        for name in PARAMS:
            ends = []
            for sign in (-1, 1):
                st, last = row["state"], row["state"]
                for _ in range(steps):
                    st = moved(st, name, sign, 0.05, math.log(1.25))
                    if st is None or self.evaluate(st)["agreeing"] < row["agreeing"]:
                        break
                    last = st
                ends.append(last[name] if name in ("zeta0_kgpm3", "lambda") else last["coefficients"][name])
            out[name] = ends
        return out

    def run(self, start_state, quick, samples, descents, restarts, seed):
        """quick: one coarse pattern search from the start. Otherwise: (1) a pattern search from the start;
        (2) `samples` random media over the whole box (log zeta0 in [1e3, 1e6] kg/m^3, log lambda in
        [0.25, 16], coefficients the generic set +- 0.15 rms), a pattern search from each of the best
        `descents` of them; (3) `restarts` pattern searches from perturbations of the best so far."""
        rng = random.Random(seed)
        start = self.evaluate(start_state)
        try:
            if quick:
                self.pattern(start, 0.1, math.log(2.0), 0.025, rng)
                return start, self.best
            print("stage 1: pattern search from the start")
            self.pattern(start, 0.16, math.log(2.0), 0.005, rng)
            print("stage 2: %d random media, then pattern searches from the best %d" % (samples, descents))
            drawn = []
            while len(drawn) < samples:
                c = {k: v + rng.gauss(0.0, 0.15) for k, v in GENERIC.items()}
                st = canonical(math.exp(rng.uniform(math.log(1e3), math.log(1e6))),
                               math.exp(rng.uniform(math.log(0.25), math.log(16.0))), c)
                if st is not None:
                    drawn.append(self.evaluate(st))
            self.sample_histogram = {}
            for r in drawn:
                self.sample_histogram[r["agreeing"]] = self.sample_histogram.get(r["agreeing"], 0) + 1
            for k, r in enumerate(sorted(drawn, key=ckey, reverse=True)[:descents]):
                print("  descent %d of %d from a sample at %d of %d cells" %
                      (k + 1, descents, r["agreeing"], r["decided_in_both"]))
                self.pattern(r, 0.16, math.log(2.0), 0.005, rng)
            print("stage 3: %d restarts from perturbations of the best" % restarts)
            for k in range(restarts):
                cand = None
                while cand is None:
                    cand = perturbed(self.best["state"], rng, 0.1, 0.3)
                self.pattern(self.evaluate(cand), 0.08, math.log(2.0) / 2, 0.005, rng)
        except Budget:
            print("map budget (%d) spent" % self.args.max_maps)
        return start, self.best


def start_state(medium):
    a = medium["alpha"]
    if a.get("model", "fourier") != "fourier":
        sys.exit("fit_dem_map_medium: --start must be a Fourier medium")
    raw = a.get("coefficients", "li2013_generic")
    coef = dict(GENERIC) if raw == "li2013_generic" else {k: float(raw.get(k, 0.0)) for k in COEF_KEYS}
    extra = set(raw) - set(COEF_KEYS) if isinstance(raw, dict) else set()
    if any(raw[k] for k in extra):
        sys.exit("fit_dem_map_medium: --start has coefficients beyond the nine fitted (%s)" % ", ".join(sorted(extra)))
    state = canonical(float(a["zeta0_kgpm3"]), float(medium.get("lambda", 1.0)), coef)
    if state is None:
        sys.exit("fit_dem_map_medium: --start is outside the search bounds")
    return state


def fit_coefficients(args):
    t0 = time.time()
    start_medium = json.load(open(args.start))
    state = start_state(start_medium)
    with tempfile.TemporaryDirectory(prefix="drft-demfit-") as work:
        search = CoefficientSearch(args, start_medium, work)
        start, best = search.run(state, args.quick, args.samples, args.descents, args.restarts, args.seed)
        plateau = None
        if not args.quick:
            print("the plateau of the best: each parameter alone moved while the agreement holds")
            search.args.max_maps = search.maps + 1000
            plateau = search.plateau(best)
    seconds = time.time() - t0
    medium = search.medium(best["state"])
    medium["description"] = (
        "The nine Li (2013) coefficients, zeta0 and lambda fitted to the cells of the DEM map %s (%s), starting "
        "from %s: %d of %d decided cells agree (%.1f %%). A ceiling for the DRFT form fitted to the map it is judged "
        "on, not a calibration (tools/fit_dem_map_medium.py --coefficients)."
        % (os.path.relpath(args.dem, ROOT), args.gravity, os.path.relpath(args.start, ROOT), best["agreeing"],
           best["decided_in_both"], 100 * best["agreement"]))
    strip = lambda r: {k: v for k, v in r.items() if k != "state"}
    medium["provenance"] = {
        "start": os.path.relpath(args.start, ROOT),
        "start_score": strip(start),
        "method": "coordinate pattern search over log(zeta0), log(lambda) and the nine coefficients (z coefficients "
                  "normalised to A00 + A10 + B11 + B01 + B-11 = 1, every coefficient within +-%g), the best of the 22 "
                  "moves taken, steps halved when none improves: %s; score: cells decided in both maps that agree "
                  "(drft compare), tie-break median max-depth ratio closest to 1 (to 0.1 %%)"
                  % (COEF_BOUND, "one coarse search from the start (--quick)" if args.quick else
                     "from the start, then from the best %d of %d random media (log zeta0 uniform in [1e3, 1e6] "
                     "kg/m^3, log lambda in [0.25, 16], the generic coefficients + 0.15 rms), then %d restarts from "
                     "perturbations of the best (coefficients + 0.1 rms, zeta0 and lambda x exp(0.3 rms))"
                     % (args.descents, args.samples, args.restarts)),
        "best": strip(best),
        "maps_evaluated": search.maps,
        "random_sample_agreeing": None if search.sample_histogram is None else
        {str(k): v for k, v in sorted(search.sample_histogram.items(), reverse=True)},
        "plateau": plateau,
        "plateau_note": "one parameter at a time moved from the best (the others fixed, the z coefficients "
                        "renormalised) in steps of 0.05 or x 1.25 while the agreeing cells stay as many: the range "
                        "of its value over which the map cannot tell the media apart",
        "seconds": round(seconds, 1),
        "improvements": search.path,
        "improvements_columns": ["map", "agreeing", "decided_in_both", "max_depth_ratio_median"],
        "seed": args.seed,
        "generated_by": "tools/fit_dem_map_medium.py --coefficients" + (" --quick" if args.quick else ""),
        "generated_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "drft_version": run([args.drft, "--version"]).strip(),
    }
    write_json(medium, args.out)
    print("best: agreement %.1f %% (%d of %d decided cells), from %.1f %% at the start; %d maps in %.0f s; wrote %s" %
          (100 * best["agreement"], best["agreeing"], best["decided_in_both"], 100 * start["agreement"], search.maps,
           seconds, args.out))


def write_json(obj, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--drft", default=os.path.join(ROOT, "build", "drft"))
    ap.add_argument("--dem", default=os.path.join(ROOT, "data", "dem_maps", "paper"), help="DEM map directory")
    ap.add_argument("--gravity", default="earth", help="the gravity of the DEM map to fit (a preset name)")
    ap.add_argument("--base", default=os.path.join(ROOT, "data", "media", "generic_li2013.json"))
    ap.add_argument("--out", help="the fitted medium (default out/dem_map_fit.json, or "
                                  "out/dem_map_fit_coefficients.json with --coefficients)")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--quick", action="store_true", help="smaller search (for a smoke test)")
    ap.add_argument("--coefficients", action="store_true",
                    help="fit the nine coefficients with zeta0 and lambda, from --start")
    ap.add_argument("--start", default=os.path.join(ROOT, "data", "media", "dem_map_fit_earth.json"),
                    help="--coefficients: the starting medium (default: the zeta0 x lambda optimum)")
    ap.add_argument("--max-maps", type=int, default=5000, help="--coefficients: most maps to evaluate")
    ap.add_argument("--samples", type=int, default=400, help="--coefficients: random media drawn over the whole box")
    ap.add_argument("--descents", type=int, default=4, help="--coefficients: pattern searches from the best samples")
    ap.add_argument("--restarts", type=int, default=6, help="--coefficients: pattern searches from perturbations of the best")
    ap.add_argument("--seed", type=int, default=1, help="--coefficients: seed of the move order and the restarts")
    args = ap.parse_args()
    if args.out is None:
        args.out = os.path.join(ROOT, "out", "dem_map_fit_coefficients.json" if args.coefficients else "dem_map_fit.json")
    if args.coefficients:
        fit_coefficients(args)
        return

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
    write_json(medium, args.out)
    print("best: zeta0 %.4g kg/m^3, lambda %.4g: agreement %.1f %% (%d of %d decided cells); wrote %s" %
          (best["zeta0_kgpm3"], best["lambda"], 100 * best["agreement"], best["agreeing"], best["decided_in_both"],
           args.out))


if __name__ == "__main__":
    main()
