#!/bin/bash
# One task of a Slurm job array: renders band $SLURM_ARRAY_TASK_ID of N.
# Environment: LANCER (the lancer binary), SCENE, TILES (N), OUTDIR, LANCER_ARGS (extra options).
#SBATCH --job-name=lancer-tiles
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${LANCER:?}" "${SCENE:?}" "${TILES:?}" "${OUTDIR:?}"
i=${SLURM_ARRAY_TASK_ID:?run as a job array}
# shellcheck disable=SC2086
"$LANCER" render "$SCENE" ${LANCER_ARGS:-} --tile "$i/$TILES" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --progress none -o "$OUTDIR/tile_$i.exr"
