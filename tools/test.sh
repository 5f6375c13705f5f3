#!/usr/bin/env bash
# The full test run: installs the outside programs the gated tests check against, then runs every test of the
# workspace with STEINITZ_TEST_ALL=1, so that a missing data file or program fails the run instead of skipping.
# (A plain `cargo test` needs only Rust: it skips those tests and says what is missing.)
# Idempotent: pieces already installed are not installed again. Used by .ci/run and by developers.
# Extra arguments go to `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."

export STEINITZ_TEST_ALL=1

if [ ! -f ../shared/data/MANIFEST.md ]; then
  echo "error: ../shared/data is missing (the shared test data must sit beside the repository)" >&2
  exit 2
fi

# networkx (PyPI): the independent planarity verdict (check_planarity) that crates/graph/tests/planarity_networkx.rs
# compares with ours on random graphs.
if ! python3 -c "import networkx" 2>/dev/null; then
  python3 -m pip install --quiet networkx
fi

# trimesh (PyPI, with numpy): the independent count of boundary edges and loops, components, duplicate faces and
# non-manifold edges of a broken mesh in crates/solid/tests/diagnose.rs (also the peer of the million-triangle
# benchmark of the dual crate).
if ! python3 -c "import trimesh" 2>/dev/null; then
  python3 -m pip install --quiet trimesh
fi

# scipy (PyPI): qhull, behind trimesh's convex_hull, the peer of the exact hull's volumes in
# crates/csg/tests/hull_data.rs.
if ! python3 -c "import scipy" 2>/dev/null; then
  python3 -m pip install --quiet scipy
fi

# polymake (Debian package): recomputes the convex hulls of the realizations and runs its own Tutte lifting in
# crates/realize/tests/polymake_crosscheck.rs. A large package: a few minutes to install.
if ! command -v polymake >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq polymake >/dev/null
  else
    echo "polymake is missing: sudo apt-get update && sudo apt-get install -y polymake" >&2
  fi
fi

# openscad (Debian package): renders the small models of crates/cli/tests/repair.rs (touching cubes and the like),
# whose meshes the builder must repair to load.
if ! command -v openscad >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq openscad >/dev/null
  else
    echo "openscad is missing: sudo apt-get update && sudo apt-get install -y openscad" >&2
  fi
fi

# gltf-validator (npm, into tools/node/node_modules, ignored by git): the Khronos glTF validator that the GLB tests
# of crates/io and crates/morph run through node (crates/io/tests/validate_glb.mjs). Node itself comes from Debian's
# nodejs and npm packages when it is missing.
if ! command -v npm >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm >/dev/null
fi
if [ ! -f tools/node/node_modules/gltf-validator/package.json ]; then
  npm install --silent --no-audit --no-fund --prefix tools/node gltf-validator >/dev/null
fi

# stl-models (npm, into tools/node/node_modules): a corpus of small ASCII and binary STL files, broken ones among
# them, that crates/files/tests/stl_models.rs loads file by file (no node needed to read them).
if [ ! -f tools/node/node_modules/stl-models/package.json ]; then
  npm install --silent --no-audit --no-fund --prefix tools/node stl-models >/dev/null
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
