#!/usr/bin/env bash
# The end of a fleet's day, once every drive's task has ended: the summary of the reports and,
# with SITE set, the day's clouds merged into one (one CRS: every drive of one site).
#   OUT=out [SITE=out/site/site.copc.laz] docs/fleet/finish-day.sh
# Environment: OUT (the drives' clouds and reports), SITE (the merged cloud; outside OUT's
# top level, where the next day's merge would take it for a drive), LIDARFUSE (the binary).
set -euo pipefail
: "${OUT:?set OUT}"
lidarfuse=${LIDARFUSE:-lidarfuse}
"$lidarfuse" summary "$OUT" -o "$OUT/summary.csv"
if [ -n "${SITE:-}" ]; then
  clouds=()
  while IFS= read -r c; do clouds+=("$c"); done < <(find "$OUT" -maxdepth 1 -type f -name '*.copc.laz' | LC_ALL=C sort)
  if [ "${#clouds[@]}" -eq 0 ]; then
    echo "finish-day: no clouds in $OUT to merge" >&2
    exit 1
  fi
  mkdir -p "$(dirname "$SITE")"
  "$lidarfuse" merge "${clouds[@]}" -o "$SITE"
fi
