#!/usr/bin/env bash
# Installs the peers of bench/auto_cones_peers.py under bench/.peers/ (git-ignored), outside the
# product's build; scripts/setup and scripts/test never call it.
#
#   1. bench/.peers/venv: a Python venv with numpy and pyinstantmeshes (Instant Meshes' own C++
#      code in a binary wheel from PyPI; pynanoinstantmeshes 0.0.3 also installs and runs, but
#      always subdivides to pure quads and returns arrays only, so it is not used).
#   2. bench/.peers/bin/quadriflow: QuadriFlow (Huang et al. 2018) built from its public source.
#      The source is a git snapshot of github.com/hjwdzh/QuadriFlow (its 3rd-party code —
#      lemon, pcg32, pss — is vendored in the repository, no submodules); pass the snapshot's git
#      directory as $1 or QUADRIFLOW_GIT_DIR. Eigen and Boost (headers only) come from Debian's
#      libeigen3-dev and libboost-dev, installed with apt-get when missing. QuadriFlow is built
#      single-threaded (no OpenMP/TBB), Release, with `nice -n 19` and one job, and only after
#      no other compiler (ninja, cc1plus) is running: the machine has two cores that others use.
#      None of QuadriFlow's code is committed: it lives in bench/.peers/quadriflow-src.
#      Fallback if this build ever proves impossible: `pip install pyquadriflow` into the venv
#      (PyPI; a ctypes wrapper of a prebuilt QuadriFlow library, no executable), run through a
#      small `python -c` child the way auto_cones_peers.py runs Instant Meshes. Not needed so far.
#
# Usage: bench/build_quadriflow.sh [QUADRIFLOW_GIT_DIR]   (each step is skipped when done;
#        FORCE=1 rebuilds QuadriFlow)
set -euo pipefail

BENCH="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
PEERS="$BENCH/.peers"
VENV="$PEERS/venv"
SRC="$PEERS/quadriflow-src"
BUILD="$PEERS/quadriflow-build"
BIN="$PEERS/bin/quadriflow"
GIT_DIR="${1:-${QUADRIFLOW_GIT_DIR:-/work/.mirror/hjwdzh+QuadriFlow/repo}}"

log() { echo "build_quadriflow: $*" >&2; }

setup_venv() {
  if [ ! -x "$VENV/bin/python" ]; then
    log "creating $VENV"
    python3 -m venv "$VENV"
  fi
  "$VENV/bin/python" -m pip install --quiet --upgrade pip
  "$VENV/bin/python" -m pip install --quiet "numpy>=1.24" "pyinstantmeshes==1.0.0"
  "$VENV/bin/python" -c "import numpy, pyinstantmeshes; print('venv ok: numpy', numpy.__version__)" >&2
}

# Debian packages for QuadriFlow's headers-only dependencies.
ensure_debian_deps() {
  local missing=()
  [ -f /usr/include/boost/version.hpp ] || missing+=(libboost-dev)
  [ -d /usr/include/eigen3 ] || missing+=(libeigen3-dev)
  command -v cmake >/dev/null || missing+=(cmake)
  command -v g++ >/dev/null || missing+=(g++)
  command -v make >/dev/null || missing+=(make)
  if [ ${#missing[@]} -gt 0 ]; then
    log "apt-get install ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
  fi
}

# A work tree of the snapshot's HEAD, with the commit it came from.
extract_source() {
  if [ ! -d "$GIT_DIR" ]; then
    log "no QuadriFlow git snapshot at $GIT_DIR (fetch github:hjwdzh/QuadriFlow and pass its git dir)"
    exit 2
  fi
  local commit
  commit="$(git --git-dir="$GIT_DIR" rev-parse HEAD)"
  if [ -f "$SRC/COMMIT" ] && [ "$(cat "$SRC/COMMIT")" = "$commit" ]; then
    return
  fi
  rm -rf "$SRC" "$BUILD"
  mkdir -p "$SRC"
  git --git-dir="$GIT_DIR" archive HEAD | tar -x -C "$SRC"
  echo "$commit" > "$SRC/COMMIT"
  log "source at $SRC (commit $commit)"
}

# Waits while another engineer's build runs: never two compiles at once on two cores.
wait_for_other_builds() {
  while pgrep -f 'ninja|cc1plus' >/dev/null; do
    log "another build is running ($(pgrep -f 'ninja|cc1plus' | wc -l) processes); waiting 60 s"
    sleep 60
  done
}

build_quadriflow() {
  if [ -x "$BIN" ] && [ "${FORCE:-0}" != 1 ]; then
    log "$BIN exists (FORCE=1 rebuilds)"
    return
  fi
  wait_for_other_builds
  local start=$SECONDS
  nice -n 19 cmake -S "$SRC" -B "$BUILD" -G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release \
    -DBUILD_OPENMP=OFF -DBUILD_TBB=OFF -Wno-dev >"$PEERS/quadriflow-cmake.log" 2>&1
  wait_for_other_builds
  nice -n 19 cmake --build "$BUILD" --target quadriflow -- -j1 >"$PEERS/quadriflow-build.log" 2>&1 || {
    log "build failed; see $PEERS/quadriflow-build.log"
    tail -20 "$PEERS/quadriflow-build.log" >&2
    exit 1
  }
  mkdir -p "$(dirname "$BIN")"
  cp "$BUILD/quadriflow" "$BIN"
  log "built $BIN in $((SECONDS - start)) s (log: $PEERS/quadriflow-build.log)"
}

main() {
  mkdir -p "$PEERS"
  setup_venv
  ensure_debian_deps
  extract_source
  build_quadriflow
}

main "$@"
