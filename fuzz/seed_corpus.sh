#!/usr/bin/env bash
# seed_corpus.sh ROOT SEEDS_BIN OUT: the seed corpus of every fuzz target as OUT/<target>/, from
# the project's samples (data/, tests/data/), the broken-file corpora, the regression inputs,
# the shared real recordings beside the checkout (../shared/data, when present) and the seeds
# kw_fuzz_seeds makes (tables, checkpoints, client messages, a recording). Big files are cut to
# their first lines (a BVH keeps its hierarchy and first frames) so that each run stays fast.
set -euo pipefail
root="$1" seeds_bin="$2" out="$3"
shared="$root/../shared/data"
rm -rf "$out"
mkdir -p "$out"
"$seeds_bin" "$out"

# copy FILE... into target folder T (missing files are skipped)
add() {
  local t="$1"
  shift
  mkdir -p "$out/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$out/$t/" || true; done
}
# the first N lines of FILE into T as NAME
add_head() {
  local t="$1" n="$2" f="$3"
  mkdir -p "$out/$t"
  [ -f "$f" ] && head -n "$n" "$f" >"$out/$t/head_$(basename "$f")" || true
}
# a BVH with its first N frames (the Frames: count made right)
add_bvh_head() {
  local n="$1" f="$2"
  mkdir -p "$out/bvh"
  [ -f "$f" ] || return 0
  awk -v n="$n" 'm > 0 { if (m++ <= n) print; next }
                 /^Frames:/ { print "Frames: " n; next }
                 /^Frame Time:/ { print; m = 1; next } { print }' "$f" >"$out/bvh/head_$(basename "$f")"
}

reg="$root/tests/data/fuzz_regressions"
for t in bvh kinect_csv keraal ntu blazepose recording param_table checkpoint theta_file client_message; do
  mkdir -p "$out/$t"
  [ -d "$reg/$t" ] && cp "$reg/$t"/* "$out/$t/" 2>/dev/null || true
done

broken="$root/tests/data/input/broken"
add_bvh_head 4 "$root/data/base_walk.bvh"
add_bvh_head 4 "$shared/mocap/cmu_02_01_walk.bvh"
add bvh "$root"/tests/data/broken/*.bvh "$root"/tests/data/lenient/*.bvh "$broken"/bvh_*

add kinect_csv "$root/tests/data/input/kinect_small.csv" "$broken"/csv_*
for f in "$shared"/kinect2/labanotation/*.csv; do add_head kinect_csv 6 "$f"; done

add keraal "$broken"/keraal_*
for f in "$shared"/kinect2/keraal/*.txt; do add_head keraal 3 "$f"; done

add ntu "$root/tests/data/input/ntu_two_bodies.skeleton" "$broken"/ntu_*

add blazepose "$root/tests/data/input/blazepose_standing.jsonl" "$broken"/blazepose_*

add recording "$broken"/rec_*

add param_table "$root"/data/params/*.json

add theta_file "$root"/data/theta/*.json
