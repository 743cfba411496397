#!/usr/bin/env bash
# A disk that fills during a run, on a real (small) file system: a tmpfs of a few kB mounted
# for the test. The run must fail with exit 1 and one line on stderr saying what could not be
# written, leave no NAME.partial file, and never present a partial log as a result: every file
# left in the folder is whole (summary.json says "failed" when it could be written at all).
# Needs root (mount); exit 77 (ctest: skipped) where a tmpfs cannot be mounted.
# Usage: disk_full.sh MONOPOD_CLI WORK_DIR
set -u
cli=$1
work=$2
mnt=$work/disk-full
mkdir -p "$mnt"
umount "$mnt" 2>/dev/null
if ! mount -t tmpfs -o size=16k tmpfs "$mnt" 2>/dev/null; then
  echo "skipped: cannot mount a tmpfs here (needs root)"
  exit 77
fi
trap 'umount "$mnt"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. The logs do not fit: the run fails while writing them.
"$cli" run damped-oscillator --out "$mnt/run" --set duration=20 --quiet >"$work/disk_full.out" 2>"$work/disk_full.err"
rc=$?
[ $rc -eq 1 ] || fail "exit $rc, should be 1 (the run failed); stderr: $(cat "$work/disk_full.err")"
[ "$(wc -l <"$work/disk_full.err")" -eq 1 ] || fail "stderr should be one line, got: $(cat "$work/disk_full.err")"
grep -q "damped-oscillator failed: write failed (disk full?): .*log.csv" "$work/disk_full.err" ||
  fail "stderr should say which file could not be written: $(cat "$work/disk_full.err")"
[ -z "$(find "$mnt" -name '*.partial')" ] || fail "partial files left: $(find "$mnt" -name '*.partial')"
[ ! -e "$mnt/run/log.csv" ] || fail "log.csv is there although it could not be written whole"
if [ -e "$mnt/run/summary.json" ]; then
  grep -q '"status": "failed"' "$mnt/run/summary.json" || fail "summary.json does not say failed"
  grep -q '"reason": "write failed (disk full?)' "$mnt/run/summary.json" || fail "summary.json has no reason"
fi

# 2. Nothing fits any more, not even summary.json: still exit 1 and one line.
rm -rf "$mnt/run"
mkdir -p "$mnt/run2"
head -c 1M /dev/zero >"$mnt/filler" 2>/dev/null  # fills the tmpfs
"$cli" run damped-oscillator --out "$mnt/run2" --set duration=20 --quiet >"$work/disk_full.out" 2>"$work/disk_full.err"
rc=$?
# The folder probe may already refuse the folder (exit 2, bad --out) or the run fails (exit 1).
case $rc in
  1) grep -q "summary.json could not be written either" "$work/disk_full.err" ||
       fail "stderr should say summary.json could not be written: $(cat "$work/disk_full.err")" ;;
  2) grep -q "the output folder cannot be written" "$work/disk_full.err" ||
       fail "exit 2 should name the folder: $(cat "$work/disk_full.err")" ;;
  *) fail "exit $rc on a full disk, should be 1 or 2; stderr: $(cat "$work/disk_full.err")" ;;
esac
[ "$(wc -l <"$work/disk_full.err")" -eq 1 ] || fail "stderr should be one line, got: $(cat "$work/disk_full.err")"
[ -z "$(find "$mnt" -name '*.partial')" ] || fail "partial files left: $(find "$mnt" -name '*.partial')"
echo "ok: $(cat "$work/disk_full.err")"

# 3. A sweep whose rows fill the disk: exit 1 (the sweep failed, the input was good), one line.
rm -f "$mnt/filler"
rm -rf "$mnt/run2"
"$cli" sweep damped-oscillator --out "$mnt/sweep" --grid kp=1:100:3000 --set duration=0.01 --threads 1 --quiet \
  >"$work/disk_full.out" 2>"$work/disk_full.err"
rc=$?
[ $rc -eq 1 ] || fail "sweep: exit $rc on a full disk, should be 1; stderr: $(cat "$work/disk_full.err")"
[ "$(wc -l <"$work/disk_full.err")" -eq 1 ] || fail "sweep: stderr should be one line, got: $(cat "$work/disk_full.err")"
grep -q "write failed (disk full?)" "$work/disk_full.err" || fail "sweep: stderr should say what: $(cat "$work/disk_full.err")"
echo "ok: sweep: $(cat "$work/disk_full.err")"
