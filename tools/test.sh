#!/usr/bin/env bash
# Installs what the tests need (test oracles and peers) and runs the whole test suite.
# Idempotent: already-installed pieces are skipped. Used by .ci/run and by developers.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -d ../shared/data ]; then
  echo "error: ../shared/data is missing (the shared test data must sit beside the repository)" >&2
  exit 2
fi

# Python oracles: networkx (planarity cross-check), trimesh + numpy (benchmark peer)
if ! python3 -c "import networkx" 2>/dev/null; then
  python3 -m pip install --quiet networkx
fi

# polymake, the independent checker of the convex realizations (about 4-5 minutes to install)
if ! command -v polymake >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq polymake >/dev/null
  else
    echo "polymake is missing: sudo apt-get install -y polymake" >&2
  fi
fi

# Khronos glTF validator for the .glb tests
if [ ! -d tools/node/node_modules/gltf-validator ]; then
  npm install --silent --no-audit --no-fund --prefix tools/node gltf-validator >/dev/null
fi

# Release mode: the exact kernel and the data-wide tests are far faster optimized.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
cargo test --workspace --release "$@" 2>&1 | tee "$log" || status=$?
# one closing line for the whole run (cargo prints one summary per test binary)
passed=$(grep -E '^test result:' "$log" | sed -E 's/.* ([0-9]+) passed.*/\1/' | awk '{s+=$1} END {print s+0}')
failed=$(grep -E '^test result:' "$log" | sed -E 's/.* ([0-9]+) failed.*/\1/' | awk '{s+=$1} END {print s+0}')
echo
echo "tests: ${passed} passed, ${failed} failed"
exit "$status"
