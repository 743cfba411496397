#!/usr/bin/env python3
"""report.html in headless Chromium: runs a scenario (`monopod run` makes its figures and the page), then
opens the page with every network request refused and reads back the page's self-test
(scenarios/report/report.js, ?selftest): the robot drawn with finite coordinates, a different
frame after the slider moves, event markers on the time axis, no resource fetched. Also
checks that the file is self-contained (no http(s) URL in a src or href, no external script
or stylesheet) and smaller than 2 MB.

Usage: check_report.py MONOPOD SOURCE_DIR OUT_DIR SCENARIO ANIMATION [--set NAME=VALUE]...
ANIMATION: dip, frank, oscillator, or none. Exit 77 (ctest: skipped) without chromium."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def fail(msg):
    sys.exit("check_report: " + msg)


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def main():
    monopod, src, out, scenario, animation = sys.argv[1:6]
    sets = sys.argv[6:]
    browser = chromium()
    if browser is None:
        print("check_report: SKIPPED: chromium is not installed (apt-get install chromium, or "
              "scripts/install-deps.sh)")
        sys.exit(SKIP)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    # `monopod run` makes the figures and the page itself (the scripts beside its bin/, in
    # share/monopod/plots, gathered there from the scenario folders by the build).
    env = dict(os.environ)
    env.pop("MONOPOD_PLOTS_DIR", None)
    env.pop("MONOPOD_REPORT", None)
    run = subprocess.run([monopod, "run", scenario, "--out", out, "--quiet"] + sets, capture_output=True, text=True,
                         env=env)
    if run.returncode != 0:
        fail("monopod run %s failed (%d): %s" % (scenario, run.returncode, run.stderr))
    page = os.path.join(out, "report.html")
    if not os.path.exists(page) or "figures and report: " not in run.stdout:
        fail("monopod run %s made no report.html: %s" % (scenario, run.stderr.strip()))
    size = os.path.getsize(page)
    if size > 2 * 1024 * 1024:
        fail("report.html is %.2f MB, should be < 2 MB" % (size / 1048576))
    with open(page) as f:
        text = f.read()
    external = re.findall(r'(?:src|href)\s*=\s*["\']?\s*(?:https?:)?//', text, re.I)
    external += re.findall(r'<link\b|<script[^>]*\bsrc=|@import|url\(\s*["\']?https?:', text, re.I)
    if external:
        fail("report.html refers to outside resources: %s" % external[:5])
    if os.path.exists(os.path.join(out, "fig4_tracking.png")) or any(n.endswith(".png") for n in os.listdir(out)):
        if "data:image/png;base64," not in text:
            fail("the figures are not inline")

    with tempfile.TemporaryDirectory() as profile:
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--user-data-dir=" + profile,
               "--proxy-server=127.0.0.1:9", "--host-resolver-rules=MAP * ~NOTFOUND", "--no-first-run",
               "--dump-dom", "file://" + os.path.abspath(page) + "?selftest"]
        dom = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    found = re.findall(r'<pre id="selftest">(\{.*?)</pre>', dom.stdout, re.S)
    if not found:
        fail("the page's self-test wrote nothing (chromium exit %d): %s" % (dom.returncode, dom.stderr[-2000:]))
    result = json.loads(found[-1].replace("&quot;", '"').replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))
    print("self-test:", json.dumps(result))
    if result.get("fetched"):
        fail("the page fetched resources: %s" % result["fetched"])
    if animation == "none":
        if result.get("animation"):
            fail("expected no animation for %s" % scenario)
        print("check_report: %s: figures, table and parameters, no animation; %.0f kB" % (scenario, size / 1024))
        return
    if not result.get("animation") or result.get("kind") != animation:
        fail("expected a %s animation, got %s" % (animation, result))
    checks = {
        "the frame has finite coordinates": result["finite"],
        "the robot is drawn (its links, a spring, the ground)": result["links"] >= (1 if animation == "oscillator" else 3)
        and result["springs"] >= 1 and result["grounds"] >= 1,
        "moving the slider changes the frame": result["frame_changed"] and result["label_changed"],
        "more than one frame": result["frames"] > 10,
    }
    if animation != "oscillator":
        checks["event markers on the time axis"] = result["events"] > 0 and result["event_markers"] > 0
    bad = [k for k, ok in checks.items() if not ok]
    if bad:
        fail("; ".join(bad) + ": " + json.dumps(result))
    print("check_report: %s: %s animation, %d frames, %d events; %.0f kB; no network" % (
        scenario, animation, result["frames"], result["events"], size / 1024))


if __name__ == "__main__":
    main()
