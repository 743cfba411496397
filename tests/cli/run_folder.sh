#!/usr/bin/env bash
# One run owns its folder (apps/monopod/run_folder.hpp):
#   1. a run into a folder an earlier run of another scenario wrote leaves none of its files;
#      manifest.json lists what this run wrote;
#   2. a folder from before manifests: the earlier files are moved into previous-run/; a
#      folder with a manifest.json no run wrote is refused and left alone;
#   3. a run stopped by SIGINT leaves no trace the next run takes for its own: no .partial
#      file, no summary.json of another run beside the new log;
#   4. a folder locked by another process (flock on DIR/.monopod.lock), or by a run under
#      way: a run and a sweep into it are refused, exit 2, one line naming the folder;
#   5. `run all` with a file where a scenario's folder should be: refused (exit 2) before
#      the first scenario runs;
#   6. an --out holding a newline: a failed run's message is still one line;
#   7. a run that fails stops at its first fault: its log ends at the last clean tick.
# Usage: run_folder.sh MONOPOD_CLI WORK_DIR
set -u
cli=$1
work=$2/run-folder
rm -rf "$work"
mkdir -p "$work"
export MONOPOD_REPORT=off
fail() { echo "FAIL: $*"; exit 1; }
lines() { wc -l <"$1"; }

# 1. Another scenario's files are gone; the manifest lists this run's.
d=$work/owned
"$cli" run hosm-landing-map --out "$d" --quiet --set cx_steps=1 --set speed_steps=1 --set horizon=0.05 \
  >/dev/null 2>"$work/err" || fail "landing map run: $(cat "$work/err")"
[ -e "$d/landing_map.csv" ] || fail "the landing map wrote no landing_map.csv: $(ls "$d")"
grep -q '"landing_map.csv"' "$d/manifest.json" || fail "manifest.json does not list landing_map.csv: $(cat "$d/manifest.json")"
echo "mine" >"$d/notes.txt"  # a file no run wrote: kept
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 >/dev/null 2>"$work/err" ||
  fail "damped-oscillator run: $(cat "$work/err")"
[ ! -e "$d/landing_map.csv" ] || fail "an earlier run's landing_map.csv is still in the folder"
[ -e "$d/notes.txt" ] || fail "a file no run wrote was removed"
grep -q '"scenario": "damped-oscillator"' "$d/summary.json" || fail "summary.json is not this run's"
grep -q '"complete": true' "$d/manifest.json" || fail "manifest.json is not complete: $(cat "$d/manifest.json")"
for f in log.csv summary.json config.toml; do
  grep -q "\"$f\"" "$d/manifest.json" || fail "manifest.json does not list $f: $(cat "$d/manifest.json")"
done
grep -q '"notes.txt"' "$d/manifest.json" && fail "manifest.json lists a file the run did not write"

# 2. A folder from before manifests.
d=$work/old
mkdir -p "$d"
echo '{"scenario": "springy-leg", "status": "ok"}' >"$d/summary.json"
echo "t,old" >"$d/events.csv"
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 >/dev/null 2>"$work/err" || fail "run: $(cat "$work/err")"
[ -e "$d/previous-run/events.csv" ] && [ -e "$d/previous-run/summary.json" ] ||
  fail "the earlier files are not in previous-run/: $(ls -R "$d")"
[ ! -e "$d/events.csv" ] || fail "an earlier run's events.csv is still beside this run's files"
grep -q '"scenario": "damped-oscillator"' "$d/summary.json" || fail "summary.json is not this run's"

# 2b. A folder of other files with a manifest.json no run wrote: refused, nothing touched.
d=$work/foreign
mkdir -p "$d"
echo '{"name": "my web app", "icons": []}' >"$d/manifest.json"
echo '{"scenario": "x", "status": "ok"}' >"$d/summary.json"
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 2 ] && grep -q "holds a manifest.json that no monopod run wrote" "$work/err" ||
  fail "a foreign manifest.json: exit $rc: $(cat "$work/err")"
grep -q "my web app" "$d/manifest.json" && [ -e "$d/summary.json" ] && [ ! -e "$d/log.csv" ] ||
  fail "a refused folder was touched: $(ls "$d")"

# 3. SIGINT mid-run, then a new run with other parameters.
d=$work/interrupted
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 >/dev/null 2>&1 || fail "first run"
set -m  # job control: a background job of a script would otherwise ignore SIGINT
"$cli" run damped-oscillator --out "$d" --quiet --set duration=9000 --set tick=0.001 >/dev/null 2>&1 &
pid=$!
set +m
for _ in $(seq 100); do grep -q '"complete": false' "$d/manifest.json" 2>/dev/null && break; sleep 0.05; done
sleep 0.3
kill -INT $pid
wait $pid
[ -e "$d/summary.json" ] && fail "the stopped run left the earlier run's summary.json beside its own files"
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.25 >/dev/null 2>"$work/err" || fail "run after the stop: $(cat "$work/err")"
[ -z "$(find "$d" -name '*.partial')" ] || fail "partial files left: $(find "$d" -name '*.partial')"
grep -q '"duration": 0.25' "$d/summary.json" || fail "summary.json is not the last run's"
rows=$(($(lines "$d/log.csv") - 1))
[ $rows -eq 251 ] || fail "log.csv has $rows rows, should be the last run's 251"

# 4. A folder locked by another process.
d=$work/locked
mkdir -p "$d"
flock "$d/.monopod.lock" sleep 20 &
holder=$!
for _ in $(seq 100); do flock -n "$d/.monopod.lock" true 2>/dev/null || break; sleep 0.05; done
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 2 ] || fail "a run into a locked folder: exit $rc, should be 2: $(cat "$work/err")"
[ "$(lines "$work/err")" -eq 1 ] || fail "a run into a locked folder: not one line: $(cat "$work/err")"
grep -q "is in use by another monopod run or sweep" "$work/err" || fail "the refusal does not say why: $(cat "$work/err")"
"$cli" sweep damped-oscillator --out "$d" --quiet --grid kp=1:2:2 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 2 ] && grep -q "is in use" "$work/err" || fail "a sweep into a locked folder: exit $rc: $(cat "$work/err")"
kill $holder
wait $holder 2>/dev/null
[ ! -e "$d/summary.json" ] || fail "the refused run wrote summary.json"
# Two runs at once into one folder: the second is refused while the first runs, and the
# first's files are whole and its own.
d=$work/two-runs
"$cli" run damped-oscillator --out "$d" --quiet --set duration=2000 >/dev/null 2>&1 &
first=$!
for _ in $(seq 200); do grep -q '"complete": false' "$d/manifest.json" 2>/dev/null && break; sleep 0.05; done
"$cli" run damped-oscillator --out "$d" --quiet --set duration=0.5 --set kp=20 >/dev/null 2>"$work/err"
rc=$?
wait $first || fail "the first of two runs failed"
[ $rc -eq 2 ] && grep -q "is in use by another monopod run or sweep" "$work/err" ||
  fail "a second run into a folder in use: exit $rc: $(cat "$work/err")"
grep -q '"duration": 2000' "$d/summary.json" || fail "summary.json is not the first run's"
[ $(($(lines "$d/log.csv") - 1)) -eq 2000001 ] || fail "log.csv is not the first run's whole log"
rm -rf "$d"

# 5. run all with a file where a scenario's folder should be.
d=$work/all
mkdir -p "$d"
echo "in the way" >"$d/damped-oscillator"
"$cli" run all --out "$d" --quiet >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 2 ] || fail "run all: exit $rc, should be 2: $(cat "$work/err")"
[ "$(lines "$work/err")" -eq 1 ] || fail "run all: not one line: $(cat "$work/err")"
grep -q "damped-oscillator" "$work/err" || fail "run all: the message does not name the folder: $(cat "$work/err")"
grep -q "== springy-leg" "$work/out" && fail "run all ran springy-leg before refusing the folder"
[ ! -e "$d/springy-leg/summary.json" ] || fail "run all ran springy-leg before refusing the folder"

# 6. A newline in --out: a failed run's message is one line.
d="$work/two
lines"
"$cli" run damped-oscillator --out "$d" --quiet --set tick=1 --set duration=1000 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 1 ] || fail "failed run: exit $rc, should be 1: $(cat "$work/err")"
[ "$(lines "$work/err")" -eq 1 ] || fail "failed run into a folder with a newline: not one line: $(cat "$work/err")"
grep -q 'two\\nlines' "$work/err" || fail "the folder is not quoted with its newline escaped: $(cat "$work/err")"

# 7. A run that fails stops at its first fault: the log ends at the last clean tick.
d=$work/first-fault
"$cli" run damped-oscillator --out "$d" --quiet --set kp=1e300 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 1 ] || fail "kp=1e300: exit $rc, should be 1: $(cat "$work/err")"
grep -q "at t = 0.001 s in the run phase" "$work/err" || fail "kp=1e300: not the first fault's time: $(cat "$work/err")"
[ "$(lines "$d/log.csv")" -eq 2 ] || fail "kp=1e300: log.csv goes on past the first fault: $(head -5 "$d/log.csv")"
grep -qi "nan\|inf" "$d/log.csv" && fail "kp=1e300: log.csv holds a value that is not finite"
echo "ok"
