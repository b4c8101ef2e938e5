#!/usr/bin/env bash
# Times a 1,000-frame ISC run through `chiro track` (the issue's target: under 10 s)
# on a synthetic flight that stays inside the 21-camera rig; prints JSON.
#   tests/bench/track_1000_frames.sh [build/bin/chiro]
set -euo pipefail
chiro=${1:-build/bin/chiro}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$chiro" synth --out "$dir" --seconds 8.334 --speed 0.25 2>/dev/null
runs=()
for i in 1 2 3; do
  start=$(date +%s%N)
  "$chiro" track --calibration "$dir/calibration.toml" --points "$dir/xypts.csv" --method isc \
    --out "$dir/states.csv" --summary "$dir/summary.json" 2>/dev/null
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  runs+=("$((ms / 1000)).$(printf '%03d' $((ms % 1000)))")
done
median=$(printf '%s\n' "${runs[@]}" | sort -n | sed -n 2p)
frames=$(($(wc -l < "$dir/states.csv") - 1))
echo "{\"benchmark\": \"chiro track --method isc\", \"frames\": $frames, \"cameras\": 21, \"seconds_runs\": [${runs[0]}, ${runs[1]}, ${runs[2]}], \"seconds_median\": $median}"
