#!/usr/bin/env bash
# Processes the INDEX-th drive (from 0, in name order) of a folder of recordings: one task of
# a fleet's day, as a Slurm array task, a Kubernetes indexed Job's pod or a GNU parallel job
# runs it (docs/fleet.md).
#
#   process-drive.sh INDEX
#
# Environment:
#   RECORDINGS  folder of drives, one folder each: capture.pcap (or .pcapng, .mcap, .bag),
#               rtk.nmea (or any GNSS log lidarfuse reads) and, if there is one, phone.csv
#   OUT         folder for the clouds and their reports: OUT/<drive>.copc.laz, ...
#   LIDARFUSE   the binary (default: lidarfuse on the PATH)
#   CRS         output CRS (default EPSG:23700); EXTRA: more flags for process
#   THREADS     worker threads (default: all the task was given)
set -euo pipefail
index=${1:?give the drive index (from 0)}
: "${RECORDINGS:?set RECORDINGS}" "${OUT:?set OUT}"
lidarfuse=${LIDARFUSE:-lidarfuse}
drives=()
while IFS= read -r d; do drives+=("$d"); done < <(find "$RECORDINGS" -mindepth 1 -maxdepth 1 -type d -printf '%f\n' | LC_ALL=C sort)
if [ "$index" -ge "${#drives[@]}" ]; then
  echo "process-drive: index $index, but $RECORDINGS holds ${#drives[@]} drives" >&2
  exit 2
fi
name=${drives[$index]}
dir=$RECORDINGS/$name
capture=$(find "$dir" -maxdepth 1 -type f \( -name 'capture.pcap' -o -name 'capture.pcapng' -o -name 'capture.mcap' -o -name 'capture.bag' \) | head -n 1)
if [ -z "$capture" ]; then
  echo "process-drive: $dir has no capture.pcap, .pcapng, .mcap or .bag" >&2
  exit 1
fi
gnss=(--gnss "$dir/rtk.nmea")
if [ -f "$dir/phone.csv" ]; then gnss+=(--gnss "$dir/phone.csv"); fi
threads=()
if [ -n "${THREADS:-}" ]; then threads=(--threads "$THREADS"); fi
mkdir -p "$OUT"
# shellcheck disable=SC2086 # EXTRA is a list of flags
exec "$lidarfuse" process "$capture" "${gnss[@]}" --crs "${CRS:-EPSG:23700}" "${threads[@]}" \
  -q ${EXTRA:-} -o "$OUT/$name.copc.laz"
