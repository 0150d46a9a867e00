#!/usr/bin/env bash
# A sweep as a SLURM array job: one shard per array task, all writing into one shared sweep directory (shards of
# one sweep run side by side there; each cell is a run directory of its own). Submit from the repository root,
# after building the jar once on the login node (./evojoint --version), so that the tasks do not all build it:
#
#   sbatch --array=1-8 samples/sweeps/slurm-sweep.sbatch samples/sweeps/radius.json runs/radius
#
# evojoint sweep reads the shard from SLURM_ARRAY_TASK_ID, counted from SLURM_ARRAY_TASK_MIN, of
# SLURM_ARRAY_TASK_COUNT shards (docs/sweeps.md). A task that fails or is cancelled is resumed by submitting
# the same array again: complete cells are skipped, started ones continue from their checkpoints.
#SBATCH --job-name=evojoint-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem=2G
#SBATCH --time=12:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
sweep="${1:?usage: sbatch --array=1-N slurm-sweep.sbatch SWEEP.json OUT_DIR}"
out="${2:?usage: sbatch --array=1-N slurm-sweep.sbatch SWEEP.json OUT_DIR}"
cd "${SLURM_SUBMIT_DIR:-.}"
exec ./evojoint sweep "$sweep" --out "$out" --threads "${SLURM_CPUS_PER_TASK:-1}"
