#!/usr/bin/env bash
# Seeds for building_loader_fuzzer from the real fixtures: each building file (the default office,
# tests/data/l_building and the broken fixtures in tests/data/broken), its map YAML and its PGM,
# joined by the fuzzer's separator line with the file references rewritten to the names the
# fuzzer writes (map.yaml, map.pgm).
#
#   tests/fuzz/make_corpus.sh OUT_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:?usage: make_corpus.sh OUT_DIR}
mkdir -p "$out"
sep=$'\n#----8<----\n'

seed() {  # building.yaml -> OUT_DIR/<name>
  local building=$1 name=$2 dir map image
  dir=$(dirname "$building")
  map=$(sed -n 's/^map: *//p' "$building" | head -1)
  {
    sed 's/^map: .*/map: map.yaml/' "$building"
    printf '%s' "$sep"
    if [[ -n "$map" && -f "$dir/$map" ]]; then
      image=$(sed -n 's/^image: *//p' "$dir/$map" | head -1)
      sed 's/^image: .*/image: map.pgm/' "$dir/$map"
      printf '%s' "$sep"
      [[ -n "$image" && -f "$(dirname "$dir/$map")/$image" ]] && cat "$(dirname "$dir/$map")/$image"
    else
      printf '%s' "$sep"
    fi
  } >"$out/$name"
}

seed "$root/simulator/worlds/office/building.yaml" office
seed "$root/tests/data/l_building/building.yaml" l_building
for f in "$root"/tests/data/broken/*.yaml; do
  grep -q '^map:' "$f" || continue  # map files themselves are reached through a building
  seed "$f" "broken_$(basename "$f" .yaml)"
done
