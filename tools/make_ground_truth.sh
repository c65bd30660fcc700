#!/bin/sh
# Regenerates samples/ground_truth/*.json (docs/eval.md): the ε-optimal distinct contact pairs
# of each sample mesh, with the ground-truth command's defaults. Deterministic: running it
# again gives the same bytes.  Usage: tools/make_ground_truth.sh [path/to/dkgrasp]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/app/dkgrasp}
for mesh in bunny_npm duck toy_wedge_block_dupface ycb_006_mustard_bottle; do
  "$bin" ground-truth "$root/samples/$mesh.obj" -o "$root/samples/ground_truth/$mesh.json"
done
