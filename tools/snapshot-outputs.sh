#!/usr/bin/env bash
# Writes what the main commands print and produce for every shared file into one folder, so that two builds can be
# compared with `diff -r`: `info --json`, `dual` (SDR and ASDR), `rebuild` from both, `realize --json` (report and
# exact coordinates) and `graph info --json`. Timings are removed from the reports, so two runs of one build agree.
#
#   tools/snapshot-outputs.sh BINARY OUT_DIR       # e.g. target/release/steinitz /tmp/after
#   diff -r /tmp/before /tmp/after                 # no output: same results
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 BINARY OUT_DIR" >&2
  exit 2
fi
bin="$(realpath "$1")"
out="$2"
cd "$(dirname "$0")/.."
data=../shared/data
if [ ! -d "$data" ]; then
  echo "error: $data is missing" >&2
  exit 2
fi
rm -rf "$out"
mkdir -p "$out"
out="$(realpath "$out")"

# Drops the keys that measure time, so that only results are compared.
strip_times() {
  python3 -c '
import json, sys
def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items() if "seconds" not in k and k != "file"}
    if isinstance(v, list):
        return [clean(x) for x in v]
    return v
for line in sys.stdin:
    line = line.strip()
    if not line:
        continue
    try:
        print(json.dumps(clean(json.loads(line)), sort_keys=True))
    except ValueError:
        print(line)
'
}

# Runs one command; records its exit status and its output (stderr with the path of the data folder removed).
run() {
  local name="$1"
  shift
  "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo "$?" >"$out/$name.status"
  sed -i "s|$data/||g; s|$out/||g" "$out/$name.stderr"
}

for f in "$data"/convex/*.off "$data"/openscad/*.off "$data"/mesh/*.off; do
  name="$(basename "$(dirname "$f")")_$(basename "$f" .off)"
  run "$name.info" "$bin" info --json "$f"
  strip_times <"$out/$name.info.stdout" >"$out/$name.info.json" && rm "$out/$name.info.stdout"
  run "$name.sdr" "$bin" dual "$f" -o "$out/$name.sdr.json"
  run "$name.asdr" "$bin" dual --augmented "$f" -o "$out/$name.asdr.json"
  if [ -f "$out/$name.asdr.json" ]; then
    run "$name.rebuild-asdr" "$bin" rebuild "$out/$name.asdr.json" -o "$out/$name.rebuilt-asdr.json"
  fi
  if [ -f "$out/$name.sdr.json" ]; then
    run "$name.rebuild-sdr" "$bin" rebuild "$out/$name.sdr.json" -o "$out/$name.rebuilt-sdr.json"
  fi
  run "$name.realize" "$bin" realize --json "$f" -o "$out/$name.realized.json"
  strip_times <"$out/$name.realize.stdout" >"$out/$name.realize.json" && rm "$out/$name.realize.stdout"
done

for f in "$data"/graphs/*.txt; do
  name="graphs_$(basename "$f" .txt)"
  run "$name.graph-info" "$bin" graph info --json "$f"
  strip_times <"$out/$name.graph-info.stdout" >"$out/$name.graph-info.json" && rm "$out/$name.graph-info.stdout"
done
# one realization per graph file (the first graph): the realizer's exact coordinates
for f in "$data"/graphs/polyhedral_n*.txt "$data"/graphs/triangulations_n*.txt; do
  name="graphs_$(basename "$f" .txt)"
  run "$name.realize" "$bin" realize --json "$f" -o "$out/$name.realized.json"
  strip_times <"$out/$name.realize.stdout" >"$out/$name.realize.json" && rm "$out/$name.realize.stdout"
done
echo "$(find "$out" -type f | wc -l) files in $out"
