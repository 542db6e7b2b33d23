#!/usr/bin/env bash
# Builds the libFuzzer harnesses of test/fuzz (the scene parser; a world
# state into MuJoCo) with clang (address and
# undefined-behaviour sanitizers) and runs each for SECONDS (default 5) on
# its corpus. New inputs libFuzzer finds go to a scratch folder, crashes to
# build/fuzz/; keep a crash's input in the corpus once it is fixed.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-5}
out="$root/build/fuzz"
mkdir -p "$out"
core="$root/src/core"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" -I/usr/include/eigen3 -DGIC_SOURCE_DIR=\"$root\" \
  "$root/test/fuzz/fuzz_scene_file.cpp" "$core/scene/scene_file.cpp" "$core/scene/scene.cpp" \
  "$core/common/yaml_fields.cpp" "$core/common/number_format.cpp" -lyaml-cpp -o "$out/fuzz_scene_file"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" -I/usr/include/eigen3 -DGIC_SOURCE_DIR=\"$root\" \
  "$root/test/fuzz/fuzz_world_state.cpp" "$core"/*/*.cpp -lmujoco -lyaml-cpp -lpthread -o "$out/fuzz_world_state"
run() {  # harness, corpus folder
  local scratch
  scratch=$(mktemp -d)
  cp "$root/test/fuzz/$2"/* "$scratch/"
  echo "== $1"
  "$out/$1" -max_total_time="$seconds" -artifact_prefix="$out/" -print_final_stats=1 "$scratch" 2>&1 | tail -n 8
  rm -rf "$scratch"
}
run fuzz_scene_file corpus_scene
run fuzz_world_state corpus_state
