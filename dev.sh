#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing, builds, and runs.
#   ./dev.sh verify [dpcheck verify flags...]   main job on the built-in default configuration
#   ./dev.sh test                               the whole test suite (what CI runs)
#   ./dev.sh deps | build [preset] | bench [benchmark flags] | bench-verify [--runs N] [-- verify flags]
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages the build and tests need; see README "Dependencies".
PACKAGES=(build-essential cmake ninja-build pkg-config git
  libeigen3-dev libboost-dev libmpfr-dev libgmp-dev libgtest-dev librapidcheck-dev
  libcli11-dev nlohmann-json3-dev libbenchmark-dev libfmt-dev libflint-arb-dev libflint-dev
  libssl-dev)
# Only the test suite needs these: xmllint validates junit.xml against the Ant schema,
# headless Chromium renders report.html (and prints it for verify --pdf), cmark-gfm
# renders summary.md as GitHub would, python3-yaml parses the README's CI snippets.
TEST_PACKAGES=(libxml2-utils chromium cmark-gfm python3-yaml)

deps() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "dev.sh: installing ${missing[*]}" >&2
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

# Both Quick start commands build the one `ci` tree (Release, warnings as errors), so the
# second reuses everything the first compiled. ccache is used when installed, never required.
build() {
  local preset="${1:-ci}"
  shift || true
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake --preset "$preset" -G Ninja "${launcher[@]}" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)" "$@"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  deps) deps "${PACKAGES[@]}" "${TEST_PACKAGES[@]}" ;;
  build) deps "${PACKAGES[@]}"; build "${1:-ci}" ;;
  verify) deps "${PACKAGES[@]}"; build ci --target dpcheck >&2; exec ./build/ci/cli/dpcheck verify --out dpcheck-out "$@" ;;
  test) deps "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"; build ci; ctest --preset ci ;;
  bench) deps "${PACKAGES[@]}"; build ci --target dpcheck_bench; exec ./build/ci/bench/dpcheck_bench "$@" ;;
  bench-verify) deps "${PACKAGES[@]}"; build ci --target dpcheck >&2
    exec bench/verify_jobs.sh --dpcheck ./build/ci/cli/dpcheck "$@" ;;
  *) echo "usage: ./dev.sh verify|test|deps|build [preset]|bench|bench-verify" >&2; exit 2 ;;
esac
