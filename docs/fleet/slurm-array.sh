#!/usr/bin/env bash
# A fleet's day on Slurm: one array task per drive, then the summary and the merge once all
# have ended.
#   sbatch --array=0-$(( $(ls -d recordings/*/ | wc -l) - 1 )) docs/fleet/slurm-array.sh
#   sbatch --dependency=afterany:<array job id> --export=ALL,OUT=out,SITE=out/site/site.copc.laz docs/fleet/finish-day.sh
#SBATCH --job-name=lidarfuse
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=logs/%A_%a.log
set -euo pipefail
export RECORDINGS=${RECORDINGS:-recordings} OUT=${OUT:-out}
export THREADS=${SLURM_CPUS_PER_TASK:-}
exec "$(dirname "$0")/process-drive.sh" "${SLURM_ARRAY_TASK_ID:?run under sbatch --array}"
