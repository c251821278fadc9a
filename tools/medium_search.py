"""Shared parts of the medium searches (tools/fit_paper_medium.py, tools/fit_dem_map_medium.py):
running drft, a candidate medium with zeta0 and lambda replaced, and the search itself (a log
grid over zeta0 x lambda, then local 5 x 5 refinements around the best point, each halving the
log step)."""
import json
import math
import subprocess
import sys


def run(cmd, who):
    """stdout of a command; exits naming `who` and the command when it fails."""
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit("%s: command failed (%d): %s\n%s" % (who, p.returncode, " ".join(cmd), p.stderr))
    return p.stdout


def medium_with(base, zeta0, lam, name):
    """A copy of the medium `base` with alpha.zeta0_kgpm3 and lambda replaced."""
    m = json.loads(json.dumps(base))
    m["name"] = name
    m["alpha"]["zeta0_kgpm3"] = zeta0
    m["lambda"] = lam
    return m


def logspace(lo, hi, n):
    return [lo * (hi / lo) ** (k / (n - 1)) for k in range(n)]


def grid_then_refine(evaluate, best_of, zetas, lams, refinements, log):
    """evaluate(zeta0, lambda) appends a row to `log` (with keys zeta0_kgpm3 and lambda);
    best_of(log) picks the best row. Returns the best row after the grid and the refinements."""
    for z in zetas:
        for lam in lams:
            evaluate(z, lam)
    best = best_of(log)
    step_z, step_l = zetas[1] / zetas[0], lams[1] / lams[0]
    for stage in range(2, 2 + refinements):
        step_z, step_l = math.sqrt(step_z), math.sqrt(step_l)
        z0, l0 = best["zeta0_kgpm3"], best["lambda"]
        print("stage %d: 5 x 5 around zeta0 %.4g, lambda %.4g" % (stage, z0, l0))
        for a in range(-2, 3):
            for b in range(-2, 3):
                if a or b:
                    evaluate(z0 * step_z ** (a / 2), l0 * step_l ** (b / 2))
        best = best_of(log)
    return best
