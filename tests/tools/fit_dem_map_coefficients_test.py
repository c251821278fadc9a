#!/usr/bin/env python3
"""tools/fit_dem_map_medium.py --coefficients recovers a planted coefficient set: a DRFT map made with the
generic Li (2013) shape but C01 lowered by 0.1 (zeta0 1e5 kg/m^3, lambda 2, where the
quasi-static term decides outcomes) stands in for the DEM map. Started from the generic shape at the same
zeta0 and lambda, which disagrees with the planted map on several cells, the quick search must reproduce
every decided cell, never accept a worse medium than the one before, and write a medium normalised to
A00 + A10 + B11 + B01 + B-11 = 1 that drft accepts and that scores what the search says it scores.

usage: fit_dem_map_coefficients_test.py DRFT_BINARY SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys


def drft_map(drft, root, medium, out):
    subprocess.run([drft, "map", os.path.join(root, "data/configs/drft_on_dem_grid.json"), "-o", out, "-q",
                    "--no-pictures", "--no-html", "--set", 'gravity=["earth"]', "--set", "medium=" + json.dumps(medium),
                    "--threads", "1"], check=True)


def agreement(drft, reference, prediction, out):
    subprocess.run([drft, "compare", reference, prediction, "-o", out, "-q", "--no-pictures"], check=True)
    s = json.load(open(os.path.join(out, "compare.json")))["all"]
    return s["agreeing"], s["decided_in_both"]


def main():
    drft, root, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    start = json.load(open(os.path.join(root, "data/media/generic_li2013.json")))
    start["alpha"]["zeta0_kgpm3"] = 1e5
    start["lambda"] = 2.0
    planted = json.loads(json.dumps(start))
    planted["alpha"]["coefficients"]["C01"] = 0.153   # 0.253 - 0.1
    start_file = os.path.join(work, "start.json")
    json.dump(start, open(start_file, "w"))
    planted_map = os.path.join(work, "planted")
    drft_map(drft, root, planted, planted_map)
    out = os.path.join(work, "fit.json")
    subprocess.run([sys.executable, os.path.join(root, "tools/fit_dem_map_medium.py"), "--coefficients", "--quick",
                    "--drft", drft, "--dem", planted_map, "--start", start_file, "--out", out, "--threads", "1"],
                   check=True, stdout=subprocess.DEVNULL)
    fit = json.load(open(out))
    prov = fit["provenance"]
    best, first = prov["best"], prov["start_score"]
    path = prov["improvements"]
    monotone = all(b[1] >= a[1] for a, b in zip(path, path[1:])) and path[0][1] == first["agreeing"] \
        and path[-1][1] == best["agreeing"]
    coef = fit["alpha"]["coefficients"]
    norm = coef["A00"] + coef["A10"] + coef["B11"] + coef["B01"] + coef["B-11"]
    # the written medium, run afresh, scores what the search reported
    drft_map(drft, root, fit, os.path.join(work, "refit"))
    again = agreement(drft, planted_map, os.path.join(work, "refit"), os.path.join(work, "cmp"))
    print("planted C01 0.153: start %d of %d, best %d of %d (rerun %d of %d) after %d maps; "
          "fitted C01 %.4g, C11 %.4g, zeta0 %.5g, lambda %.5g; normalisation %.4f"
          % (first["agreeing"], first["decided_in_both"], best["agreeing"], best["decided_in_both"], again[0],
             again[1], prov["maps_evaluated"], coef["C01"], coef["C11"], fit["alpha"]["zeta0_kgpm3"], fit["lambda"],
             norm))
    ok = (best["agreement"] == 1.0 and first["agreement"] < 0.95 and monotone and abs(norm - 1) < 1e-9
          and again == (best["agreeing"], best["decided_in_both"]) and fit["name"] == "dem_map_fit_coefficients")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
