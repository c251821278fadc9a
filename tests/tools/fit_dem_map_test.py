#!/usr/bin/env python3
"""tools/fit_dem_map_medium.py recovers a planted medium: a DRFT map made with a known (zeta0,
lambda) on the DEM grid stands in for the DEM map; the quick search (whose grid holds that point)
must find a medium that reproduces every decided cell, while most of its grid does not.

usage: fit_dem_map_test.py DRFT_BINARY SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys


def main():
    drft, root, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    base = json.load(open(os.path.join(root, "data/media/generic_li2013.json")))
    base["alpha"]["zeta0_kgpm3"] = 1e4  # on the quick grid: zeta0 in {1e3, 1e4, 1e5, 1e6}
    base["lambda"] = 1.0                # lambda in {0.25, 1, 4, 16}
    planted = os.path.join(work, "planted")
    subprocess.run([drft, "map", os.path.join(root, "data/configs/drft_on_dem_grid.json"), "-o", planted, "-q",
                    "--no-pictures", "--no-html", "--set", 'gravity=["earth"]', "--set", "medium=" + json.dumps(base)],
                   check=True)
    out = os.path.join(work, "fit.json")
    subprocess.run([sys.executable, os.path.join(root, "tools/fit_dem_map_medium.py"), "--quick", "--drft", drft,
                    "--dem", planted, "--out", out, "--threads", "1"], check=True, stdout=subprocess.DEVNULL)
    fit = json.load(open(out))
    best = fit["provenance"]["best"]
    search = fit["provenance"]["search"]
    worst = min(r[2] / r[3] for r in search)
    print("planted zeta0 1e4, lambda 1: best zeta0 %.4g, lambda %.4g, agreement %.3f; worst of the %d candidates %.3f"
          % (best["zeta0_kgpm3"], best["lambda"], best["agreement"], len(search), worst))
    ok = best["agreement"] == 1.0 and worst < 0.9 and fit["name"] == "dem_map_fit"
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
