#!/usr/bin/env bash
# The main job's wall time with one process and with two, measured back to back.
#
#   bench/verify_jobs.sh [--runs N] [--dpcheck PATH] [-- VERIFY_FLAGS...]
#
# Runs `dpcheck verify --jobs 1` and `--jobs 2` N times each (default 3), alternating which
# goes first from round to round so that a drift in machine load falls on both, each into a
# fresh directory, with VERIFY_FLAGS added to both (e.g. `-- --cases 10000`). Prints one
# line per run (wall and CPU seconds), the machine, and the medians and their ratio:
#   verify_jobs: median wall jobs 1 28.20 s, jobs 2 14.61 s, speed-up 1.93x (3 runs each)
# Every run's results.json must equal the first one's apart from its provenance (date,
# command line): a speed-up that changed the answer is no speed-up. Exit 0 when they do, 1
# when they do not or a run fails, 2 on bad usage.
set -euo pipefail

runs=3
dpcheck=./build/ci/cli/dpcheck
usage="usage: bench/verify_jobs.sh [--runs N] [--dpcheck PATH] [-- VERIFY_FLAGS...]"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs)
      [ $# -ge 2 ] || { echo "verify_jobs: --runs needs a value (a whole number >= 1); $usage" >&2; exit 2; }
      runs="$2"; shift 2 ;;
    --dpcheck)
      [ $# -ge 2 ] && [ -n "$2" ] || { echo "verify_jobs: --dpcheck needs a path to the dpcheck binary; $usage" >&2; exit 2; }
      dpcheck="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "verify_jobs: unknown argument '$1'; $usage" >&2; exit 2 ;;
  esac
done
if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
  echo "verify_jobs: --runs '$runs' is not a whole number >= 1; $usage" >&2
  exit 2
fi
if [ ! -x "$dpcheck" ]; then
  echo "verify_jobs: '$dpcheck' is not an executable dpcheck (build it: ./dev.sh build); $usage" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

model="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
echo "verify_jobs: machine: ${model:-unknown}, $(nproc) cores; load average at start:" \
  "$(cut -d' ' -f1-3 /proc/loadavg)"

# One run: prints "WALL CPU" in seconds; its report goes to $work/jN-rR.
one() {
  local jobs="$1" round="$2" out="$work/j$1-r$2"
  shift 2
  local t0 t1 c0 c1 rc=0 me="$BASHPID"
  # utime + stime of this (sub)shell's waited-for children, in clock ticks: dpcheck and,
  # through it, its workers.
  c0="$(awk '{print $16 + $17}' "/proc/$me/stat")"
  t0="$(date +%s.%N)"
  "$dpcheck" verify --jobs "$jobs" --out "$out" -q "$@" >"$out.log" 2>&1 || rc=$?
  t1="$(date +%s.%N)"
  c1="$(awk '{print $16 + $17}' "/proc/$me/stat")"
  # Exit 1 is a gate's verdict, not a failed run; anything else is.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
    echo "verify_jobs: dpcheck verify --jobs $jobs exited $rc:" >&2
    cat "$out.log" >&2
    return 1
  fi
  awk -v a="$t0" -v b="$t1" -v c="$c0" -v d="$c1" -v hz="$(getconf CLK_TCK)" \
    'BEGIN { printf "%.2f %.2f\n", b - a, (d - c) / hz }'
}

walls1=() walls2=()
for ((r = 1; r <= runs; r++)); do
  order=(1 2)
  [ $((r % 2)) -eq 0 ] && order=(2 1)
  for j in "${order[@]}"; do
    result="$(one "$j" "$r" "$@")" || exit 1
    read -r wall cpu <<<"$result"
    echo "verify_jobs: round $r, --jobs $j: ${wall} s wall, ${cpu} s CPU"
    if [ "$j" -eq 1 ]; then walls1+=("$wall"); else walls2+=("$wall"); fi
  done
done

# The same answer from every run: results.json apart from its provenance.
python3 - "$work" <<'EOF' || exit 1
import json, pathlib, sys
dirs = sorted(pathlib.Path(sys.argv[1]).glob("j*-r*/"))
def answer(d):
    doc = json.loads((d / "results.json").read_text())
    doc.pop("provenance", None)
    return doc
first = answer(dirs[0])
for d in dirs[1:]:
    if answer(d) != first:
        print(f"verify_jobs: {d.name}'s results.json differs from {dirs[0].name}'s "
              "beyond its provenance", file=sys.stderr)
        sys.exit(1)
EOF

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
m1="$(median "${walls1[@]}")"
m2="$(median "${walls2[@]}")"
awk -v a="$m1" -v b="$m2" -v n="$runs" 'BEGIN {
  printf "verify_jobs: median wall jobs 1 %.2f s, jobs 2 %.2f s, speed-up %.2fx (%d run%s each)\n", a, b, a / b, n, n == 1 ? "" : "s" }'
