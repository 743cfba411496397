#!/usr/bin/env bash
# CPU time (user + sys: steadier than wall time on a shared machine), wall time and peak
# memory of compiling each test and scenario translation unit, one at a
# time, with the exact commands of BUILD_DIR/compile_commands.json (objects go to /dev/null,
# so the build tree is untouched). Prints a Markdown table, slowest first.
# Usage: bench/compile_times.sh [BUILD_DIR] [REGEX]   (default: build, tests/|apps/monopod/)
set -euo pipefail
build=${1:-build}
filter=${2:-'/(tests|apps/monopod)/'}
python3 - "$build/compile_commands.json" "$filter" <<'PY'
import json, re, shlex, subprocess, sys, os
db, pattern = sys.argv[1], re.compile(sys.argv[2])
rows = []
for e in json.load(open(db)):
    f = e["file"]
    if not pattern.search(f):
        continue
    args = shlex.split(e["command"]) if "command" in e else e["arguments"]
    out, skip = [], False
    for i, a in enumerate(args):
        if skip:
            skip = False
            continue
        if a in ("-o", "-MT", "-MF"):
            skip = True
            if a == "-o":
                out += ["-o", "/dev/null"]
            continue
        if a == "-MD":
            continue
        out.append(a)
    cmd = ["/usr/bin/time", "-f", "%e %U %S %M"] + out
    r = subprocess.run(cmd, cwd=e["directory"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"compile failed: {f}\n{r.stderr}", file=sys.stderr)
        continue
    wall, user, sys_, kb = r.stderr.strip().splitlines()[-1].split()
    rows.append((float(user) + float(sys_), float(wall), int(kb) // 1024, f))
    print(f"{rows[-1][0]:.1f} s  {f}", file=sys.stderr)
rows.sort(reverse=True)
src = os.path.commonpath([r[3] for r in rows]) if rows else ""
print("| translation unit | CPU s | wall s | peak MB |")
print("|---|---:|---:|---:|")
for cpu, wall, mb, f in rows:
    print(f"| {os.path.relpath(f, src)} | {cpu:.1f} | {wall:.1f} | {mb} |")
print(f"| **total** | {sum(r[0] for r in rows):.1f} | {sum(r[1] for r in rows):.1f} | |")
PY
