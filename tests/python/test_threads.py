"""drft.run and drft.map from several Python threads at once give the results of serial calls (the
library keeps no global state; the GIL is released while solving)."""

import threading

import drft

EXAMPLE = "data/configs/paper_example.json"
LAUNCHES = [(fr, angle) for fr in (5, 10, 15, 24.87) for angle in (20, 45, 70)]


def solve(fr, angle):
    r = drft.run(EXAMPLE, **{"launch.froude": fr, "launch.angle_deg": angle, "medium": "paper_fit"})
    return r.outcome, r.max_depth_over_radius, r.trajectory["z_m"].tobytes()


def test_two_threads_running_impacts_equal_serial(src, monkeypatch):
    monkeypatch.chdir(src)
    serial = [solve(*l) for l in LAUNCHES]
    results = [[None] * len(LAUNCHES) for _ in range(2)]
    errors = []

    def worker(k):
        try:
            for i in range(len(LAUNCHES)):
                j = (i + 5 * k) % len(LAUNCHES)  # the two threads in different orders
                results[k][j] = solve(*LAUNCHES[j])
        except Exception as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert results[0] == serial and results[1] == serial


def test_maps_in_two_threads_equal_serial(src, monkeypatch):
    monkeypatch.chdir(src)
    small = {"map.froude.count": 5, "map.angle_deg.count": 4, "gravity": ["earth", "moon"]}
    serial = drft.map("data/configs/paper_map.json", threads=1, **small)
    out = [None, None]

    def worker(k):
        out[k] = drft.map("data/configs/paper_map.json", threads=1, **small)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for m in out:
        assert (m.codes == serial.codes).all()
        assert (m.max_depth_over_radius.tobytes() == serial.max_depth_over_radius.tobytes())
