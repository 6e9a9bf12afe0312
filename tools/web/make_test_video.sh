#!/usr/bin/env bash
# Makes the browser tests' fake-webcam video (tests/data/web/person_arms.mjpeg) with the project's
# own renderer: the character as a person in front of a webcam (./kw render --performance wave,
# posed, not simulated), standing still, then raising its arms; MJPEG of 4:2:0 JPEG frames, as
# Chromium's --use-file-for-fake-video-capture wants them. The picture is the project's own work.
#   tools/web/make_test_video.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# the wave routine from 0.3 s (1.2 s still) to 7.5 s (both arms up), at 30 Hz
"$build/src/app/kinectwalker" render --performance wave --from 0.3 --to 7.5 --width 320 --height 240 \
  --frames 8 --out "$tmp/person.png"
mkdir -p "$root/tests/data/web"
ffmpeg -loglevel error -y -i "$tmp/person.mp4" -pix_fmt yuvj420p -q:v 9 -f mjpeg \
  "$root/tests/data/web/person_arms.mjpeg"
mkdir -p "$root/out" && cp "$tmp/person.png" "$root/out/person_arms_sheet.png"
ls -la "$root/tests/data/web/"
