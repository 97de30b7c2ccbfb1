#!/usr/bin/env bash
# A fleet's day on one machine with GNU parallel: the same per-drive task as the Slurm array
# and the Kubernetes Job, JOBS at a time, then the summary and (with SITE set) the merge.
#   RECORDINGS=recordings OUT=out [SITE=out/site/site.copc.laz] docs/fleet/parallel.sh [JOBS]
set -euo pipefail
: "${RECORDINGS:?set RECORDINGS}" "${OUT:?set OUT}"
jobs=${1:-1}
here=$(dirname "$0")
n=$(find "$RECORDINGS" -mindepth 1 -maxdepth 1 -type d | wc -l)
if [ "$n" -eq 0 ]; then
  echo "parallel.sh: no drives in $RECORDINGS" >&2
  exit 2
fi
export RECORDINGS OUT
# Every task runs; a failed one is counted in parallel's exit status and the summary skips it.
status=0
seq 0 $((n - 1)) | parallel --jobs "$jobs" --halt never "$here/process-drive.sh" {} || status=$?
"$here/finish-day.sh"
exit "$status"
