#!/usr/bin/env bash
# What a user sees of every bundled mesh, written so that two builds can be compared with
# `diff -r`: analysis.json (--per-node, timings stripped: timings_ms and search.ms) and the
# sheet PNGs (--no-timings) of samples/*.obj and tests/data (tests/data/bad where analyze
# succeeds), and each run's stderr and exit code. A change that must not change behaviour
# (a refactor) leaves `diff -r` silent.
#   tools/output_snapshot.sh BINARY OUTDIR
set -u
bin=$(realpath "$1"); out=$2
repo=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
export OMP_WAIT_POLICY=passive
strip_timings() {
  python3 - "$1" <<'PY'
import json, sys
path = sys.argv[1]
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("timings_ms", "ms")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
json.dump(strip(json.load(open(path))), open(path + ".stripped", "w"), indent=1, sort_keys=True)
PY
  rm "$1"
}
for m in "$repo"/samples/*.obj "$repo"/tests/data/*.* "$repo"/tests/data/bad/*; do
  case "$m" in *.md|*.py) continue;; esac
  [ -d "$m" ] && continue
  d="$out/$(basename "$m" | tr ' ' '_')"; mkdir -p "$d"
  if "$bin" analyze "$m" -o "$d/a" --per-node > /dev/null 2> "$d/stderr"; then
    strip_timings "$d/a/analysis.json"
  else
    echo "exit $?" >> "$d/stderr"
  fi
done
for m in "$repo"/samples/*.obj "$repo"/tests/data/*.obj "$repo"/tests/data/*.off "$repo"/tests/data/*.stl; do
  d="$out/$(basename "$m")"
  "$bin" sheet "$m" -o "$d/s" --no-timings > /dev/null 2>> "$d/stderr" || echo "sheet exit $?" >> "$d/stderr"
  rm -f "$d/s/analysis.json"
done
