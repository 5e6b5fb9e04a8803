#!/bin/bash
# The dependent job: merges the N tiles of render-tiles.sbatch into one EXR.
# Environment: LANCER, TILES, OUTDIR, OUTPUT (the full image).
#SBATCH --job-name=lancer-merge
set -euo pipefail
: "${LANCER:?}" "${TILES:?}" "${OUTDIR:?}" "${OUTPUT:?}"
pieces=()
for ((i = 0; i < TILES; i++)); do pieces+=("$OUTDIR/tile_$i.exr"); done
"$LANCER" merge "${pieces[@]}" -o "$OUTPUT"
