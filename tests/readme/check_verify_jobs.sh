#!/usr/bin/env bash
# Negative controls of bench/verify_jobs.sh, on a stand-in for dpcheck (no build needed):
# a run whose answer depends on --jobs must fail the script (exit 1, naming the run), bad
# usage must exit 2 with one line, and a stand-in that answers alike must pass.
#   check_verify_jobs.sh SCRIPT
set -uo pipefail
script="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
fail=0
check() {  # check NAME EXPECTED_EXIT PATTERN -- command...
  local name="$1" want="$2" pattern="$3"
  shift 4
  local out rc=0
  out="$("$@" 2>&1)" || rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qE "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $rc (want $want), output:"
    echo "$out"
    fail=1
  else
    echo "ok   $name"
  fi
}

# A stand-in: `verify --jobs N --out DIR -q ...` writes DIR/results.json. With ANSWER=jobs
# the answer is the job count (a parallel run that changed the result).
cat >"$dir/fake" <<'FAKE'
#!/usr/bin/env bash
jobs="" out=""
while [ $# -gt 0 ]; do
  case "$1" in --jobs) jobs="$2"; shift 2 ;; --out) out="$2"; shift 2 ;; *) shift ;; esac
done
mkdir -p "$out"
answer=42
[ "${ANSWER:-}" = jobs ] && answer="$jobs"
printf '{"provenance": {"command_line": "verify --jobs %s"}, "answer": %s}\n' "$jobs" "$answer" >"$out/results.json"
exit "${EXIT:-0}"
FAKE
chmod +x "$dir/fake"

check "same answer passes" 0 "speed-up [0-9.]+x \(2 runs each\)" -- \
  "$script" --runs 2 --dpcheck "$dir/fake"
check "a gate's exit 1 is a run" 0 "speed-up" -- env EXIT=1 "$script" --runs 1 --dpcheck "$dir/fake"
check "an answer that depends on --jobs fails" 1 "results.json differs" -- \
  env ANSWER=jobs "$script" --runs 1 --dpcheck "$dir/fake"
check "a run that exits 2 fails" 1 "exited 2" -- env EXIT=2 "$script" --runs 1 --dpcheck "$dir/fake"
check "--runs 0 is refused" 2 "^verify_jobs: --runs '0' is not a whole number >= 1; usage" -- \
  "$script" --runs 0 --dpcheck "$dir/fake"
check "--runs without a value is refused" 2 "^verify_jobs: --runs needs a value" -- "$script" --runs
check "a missing binary is refused" 2 "is not an executable dpcheck" -- \
  "$script" --dpcheck "$dir/none"
check "an unknown argument is refused" 2 "unknown argument '--jobs'" -- "$script" --jobs 2
exit "$fail"
