"""Call overhead of each binding benchmark module found on PYTHONPATH (median of 7 timeit
repeats, ns per call), and each module's file size."""
import importlib
import os
import timeit

for name in ("bench_pybind11", "bench_nanobind"):
    try:
        m = importlib.import_module(name)
    except ImportError:
        print("%s: not built" % name)
        continue
    size = os.path.getsize(m.__file__)
    calls = {"noop()": (m.noop, ()), "add(1, 2)": (m.add, (1, 2)),
             "run_like(name, 3 sets, out, False)": (m.run_like, ("springy-leg", ["K=2500", "tick=0.001", "gap=0.5"], "", False))}
    for what, (f, args) in calls.items():
        n = 200000
        t = sorted(timeit.repeat(lambda: f(*args), number=n, repeat=7))[3] / n
        print("%s: %-36s %6.0f ns" % (name, what, t * 1e9))
    print("%s: module size %.0f kB" % (name, size / 1024))
