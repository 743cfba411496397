"""The Python module against the CLI it shares its code with (ctest: python:module).

Environment (tests/python/CMakeLists.txt sets it): PYTHONPATH holds build/python,
MONOPOD_CLI is the `monopod` binary of the same build.
"""
import csv
import re
import glob
import json
import os
import subprocess
import tempfile
import threading
import time

import numpy as np
import pytest

import monopod

CLI = os.environ.get("MONOPOD_CLI", "monopod")
ENV = dict(os.environ, MONOPOD_REPORT="off")


# The wall clock's figures, the only ones two runs may differ in (as tests/cli/determinism.cmake).
WALL_CLOCK = ("wall_time_s", "real_time_factor")


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK and not k.startswith("planner_time_")}


def cli(*args, check=True):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, env=ENV)
    if check and p.returncode != 0:
        raise AssertionError("monopod %s exited %d: %s" % (" ".join(args), p.returncode, p.stderr))
    return p


def cli_error(*args):
    """The one line the CLI prints for bad input, without its "monopod: " prefix."""
    p = cli(*args, check=False)
    assert p.returncode == 2, p
    line = p.stderr.strip()
    assert line.startswith("monopod: ") and "\n" not in line, line
    return line[len("monopod: "):]


def test_scenarios_are_the_cli_list():
    names = [l.split()[0] for l in cli("list").stdout.splitlines() if l and not l.startswith(" ")]
    assert list(monopod.scenarios()) == names
    assert "springy-leg" in names and all(monopod.scenarios().values())


def test_config_is_print_config():
    for name in monopod.scenarios():
        assert monopod.config_toml(name) == cli("run", name, "--print-config").stdout
    assert monopod.config_toml("springy-leg", K=2500, robot__c2=0.1) == \
        cli("run", "springy-leg", "--set", "K=2500", "--set", "robot.c2=0.1", "--print-config").stdout
    c = monopod.config("springy-leg", {"robot": {"K": 2600}})
    assert c["robot"]["K"] == 2600 and c["touchdown_speed"] == 1.9
    p = monopod.parameters("springy-leg")["robot.K"]
    assert p.unit == "N/m" and p.bound == "> 0" and p.description


@pytest.mark.parametrize("name,sets", [("springy-leg", {"K": 2500}), ("damped-oscillator", {"kp": 20.5, "duration": 2})])
def test_run_summary_equals_the_cli_to_the_last_digit(tmp_path, name, sets):
    r = monopod.run(name, sets)
    cli("run", name, "--out", str(tmp_path), "--quiet", "--no-report", *sum([["--set", "%s=%s" % kv] for kv in sets.items()], []))
    with open(tmp_path / "summary.json") as f:
        expected = json.load(f)
    assert r.status == "ok" and r.reason is None
    assert without_wall_clock(r.summary) == without_wall_clock(expected)  # every float compared exactly
    assert set(r.summary) == set(expected)
    assert r.paper_table == expected.get("paper_table", [])
    # The logs: every CSV the CLI wrote, every column, the same numbers.
    files = sorted(os.path.basename(p)[:-4] for p in glob.glob(str(tmp_path / "*.csv")))
    assert sorted(r.logs) == files
    with open(tmp_path / "log.csv", newline="") as f:
        rows = list(csv.reader(f))
    log = r.logs["log"]
    assert list(log.dtype.names) == rows[0] and len(log) == len(rows) - 1
    for i, column in enumerate(rows[0]):
        np.testing.assert_array_equal(log[column], np.array([float(row[i]) for row in rows[1:]]))


def test_springy_leg_logs_and_events():
    r = monopod.run("springy-leg", robot__K=2500)
    assert r.summary["parameters"]["robot"]["K"] == 2500
    q2 = r.logs["log"]["q2 [m]"]
    assert q2.dtype == np.float64 and len(q2) > 1000
    assert r.events and {"t [s]", "name [-]"} <= set(r.events[0])  # events.csv's columns
    assert isinstance(r.events[0]["t [s]"], float)
    assert [e["name [-]"] for e in r.events[:2]] == ["liftoff", "touchdown"], r.events[:2]


def test_files_only_with_out(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    os.makedirs(tmp_path / "tmp")
    tempfile.tempdir = None
    try:
        r = monopod.run("damped-oscillator", duration=1)
        assert len(r.logs["log"]) > 0 and r.out is None
        assert os.listdir(tmp_path / "tmp") == []  # the private folder is gone
        r = monopod.run("damped-oscillator", duration=1, logs=False)
        assert r.logs is None and r.summary["status"] == "ok"
        out = tmp_path / "out"
        r = monopod.run("damped-oscillator", duration=1, out=out)
        # what `monopod run --no-report` leaves: the run owns the folder (lock, manifest)
        assert sorted(os.listdir(out)) == [".monopod.lock", "config.toml", "log.csv", "manifest.json", "summary.json"]
        with open(out / "summary.json") as f:
            assert json.load(f) == r.summary
        with open(out / "manifest.json") as f:
            assert "log.csv" in json.dumps(json.load(f))
        (out / "other.csv").write_text("a file no run wrote\n")
        # a second run into the folder replaces what the first wrote, keeps what no run wrote
        r2 = monopod.run("damped-oscillator", duration=0.5, out=out)
        with open(out / "summary.json") as f:
            assert json.load(f) == r2.summary and r2.summary["parameters"]["duration"] == 0.5
        assert (out / "other.csv").exists()
    finally:
        tempfile.tempdir = None


@pytest.mark.parametrize("args,kwargs", [
    (["run", "springy-leg", "--set", "K=-1", "--print-config"], {"K": -1}),
    (["run", "damped-oscillator", "--set", "kq=1", "--print-config"], {"kq": 1}),
    (["run", "damped-oscillator", "--set", "kp=abc", "--print-config"], {"kp": "abc"}),
    (["run", "springy-leg", "--set", "robot.c2=0.4", "--print-config"], {"robot__c2": 0.4}),
    (["run", "springy-leg", "--set", "integrator=rk4", "--print-config"], {"integrator": "rk4"}),
    # the run-length check every run goes through (a row count that would wrap)
    (["run", "damped-oscillator", "--set", "duration=4.611686018427388e18", "--set", "tick=1", "--print-config"],
     {"duration": 4.611686018427388e18, "tick": 1}),
])
def test_bad_parameter_is_value_error_with_the_cli_message(args, kwargs):
    expected = cli_error(*args)
    with pytest.raises(ValueError) as e:
        monopod.run(args[1], **kwargs)
    assert str(e.value) == expected


def test_unknown_scenario_and_bad_axes():
    with pytest.raises(ValueError) as e:
        monopod.run("no-such-scenario")
    assert str(e.value) == cli_error("run", "no-such-scenario", "--out", "unused")
    with pytest.raises(ValueError) as e:
        monopod.sweep("damped-oscillator", grid={"kq": (1, 2, 2)})
    assert str(e.value) == cli_error("sweep", "damped-oscillator", "--out", "unused", "--grid", "kq=1:2:2")
    with pytest.raises(ValueError) as e:
        monopod.sweep("damped-oscillator", grid={"kp": (1, 2, 0.5)})
    assert str(e.value) == cli_error("sweep", "damped-oscillator", "--out", "unused", "--grid", "kp=1:2:0.5")


def test_failed_run_has_status_failed_and_the_cli_reason(tmp_path):
    r = monopod.run("damped-oscillator", tick=1, duration=1000)
    p = cli("run", "damped-oscillator", "--out", str(tmp_path), "--set", "tick=1", "--set", "duration=1000", check=False)
    assert p.returncode == 1
    assert r.status == "failed" and r.summary["status"] == "failed"
    assert "the integrator refused the step (nonfinite_state)" in r.reason
    assert ("damped-oscillator failed: %s (" % r.reason) in p.stderr
    with open(tmp_path / "summary.json") as f:
        assert json.load(f) == r.summary


SWEEP = ["--grid", "kp=10:100:4", "--grid", "tick=0.001:0.9:3", "--random", "kd=0.1:5", "--samples", "2",
         "--seed", "7", "--set", "duration=1000"]


def test_sweep_rows_equal_monopod_sweep(tmp_path):
    s = monopod.sweep("damped-oscillator", grid={"kp": (10, 100, 4), "tick": (0.001, 0.9, 3)},
                      random={"kd": (0.1, 5)}, samples=2, seed=7, duration=1000, threads=2)
    cli("sweep", "damped-oscillator", *SWEEP, "--out", str(tmp_path), "--quiet")
    with open(tmp_path / "runs.csv") as f:
        text = f.read()
    assert "\n".join([",".join(s.columns)] + s.lines) + "\n" == text  # byte for byte
    # figures of failed runs that did not happen are empty fields, never nan or inf
    assert not re.search(r"(^|,)-?(nan|inf)(,|$)", text, re.M | re.I)
    with open(tmp_path / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(s) == len(rows) == 24
    assert list(s["class"]) == [r["class"] for r in rows]
    for name in ("kp", "tick", "kd", "final_position_m", "max_error_vs_closed_form_m"):
        column = [r[s.columns[[c.split(".")[-1] for c in s.columns].index(name)]] for r in rows]
        np.testing.assert_array_equal(s[name], np.array([float(v) if v else np.nan for v in column]))
    counts = s.counts()
    assert counts["survived"] > 0 and counts["failed"] > 0  # tick = 0.9: RK4 unstable
    # each failed run says what failed first and where (the CLI's one line)
    assert all(reason.endswith("in the run phase") and ("the integrator refused the step" in reason or
                                                        "a block computed a non-finite output" in reason)
               for reason, c in zip(s["reason"], s["class"]) if c == "failed")


def test_sweep_with_out_is_monopod_sweep(tmp_path):
    s = monopod.sweep("damped-oscillator", grid={"kp": (10, 100, 4), "tick": (0.001, 0.9, 3)},
                      random={"kd": (0.1, 5)}, samples=2, seed=7, duration=1000, out=tmp_path / "py")
    cli("sweep", "damped-oscillator", *SWEEP, "--out", str(tmp_path / "cli"), "--quiet")
    for f in ("runs.csv", "sweep.json"):
        with open(tmp_path / "py" / f) as a, open(tmp_path / "cli" / f) as b:
            assert a.read() == b.read(), f
    assert len(s) == 24 and not os.path.exists(tmp_path / "py" / "map.png")  # report=False


def test_sweep_report_from_python(tmp_path):
    s = monopod.sweep("damped-oscillator", grid={"kp": (5, 40, 3), "kd": (0.5, 4, 2)}, out=tmp_path, report=True,
                      figure="final_position_m")
    assert len(s) == 6 and os.path.getsize(tmp_path / "map.png") > 10000
    with open(tmp_path / "report.html") as f:
        assert "a heat map of the class over kp and kd, and of final_position_m beside it" in f.read()


def test_gil_released_while_cpp_runs():
    """The main thread keeps running Python while another thread is inside a run."""
    done = threading.Event()
    calls, gaps = [], []

    def work():
        for _ in range(2):
            t0 = time.perf_counter()
            monopod.run("springy-leg", logs=False)
            calls.append(time.perf_counter() - t0)
        done.set()

    t = threading.Thread(target=work)
    last = time.perf_counter()
    t.start()
    while not done.is_set():
        time.sleep(0.002)
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
    t.join()
    assert min(calls) > 0.05, "a run should take long enough to tell: %s s" % calls
    # Held GIL: a pause of the main thread as long as a whole run. Released: it wakes every
    # few ms.
    assert max(gaps) < 0.5 * min(calls), (max(gaps), calls)


def rss_kib():
    with open("/proc/self/status") as f:
        return next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))


def test_rss_flat_over_1000_runs():
    for _ in range(100):  # warm-up: allocator pools, numpy's caches
        monopod.run("damped-oscillator")
    before = rss_kib()
    for _ in range(900):
        r = monopod.run("damped-oscillator")
    after = rss_kib()
    # One run's log is 5001 rows x 4 columns (160 kB): a leak of a log a run would be 140 MB.
    assert r.status == "ok" and len(r.logs["log"]) == 5001
    assert after - before < 8 * 1024, "RSS grew %d kB over 900 runs" % (after - before)


def test_readme_python_block_runs():
    """The README's Python section is code that runs, with the results it names."""
    readme = os.path.join(os.path.dirname(__file__), "..", "..", "README.md")
    with open(readme) as f:
        text = f.read()
    block = text.split("## Python", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    scope = {}
    exec(compile(block, "README.md (Python)", "exec"), scope)
    assert scope["r"].status == "ok" and scope["r"].summary["parameters"]["robot"]["K"] == 2500
    assert len(scope["s"]) == 6 and set(scope["s"]["class"]) <= {"survived", "fell", "failed"}
    line = [l for l in text.split("## Python", 1)[1].splitlines() if l.strip().startswith("python3 -c")][0]
    assert subprocess.run(["/usr/bin/python3", "-c", line.split('"')[1]], capture_output=True, text=True,
                          env=ENV).stdout.strip().splitlines()[-1] == "ok"
