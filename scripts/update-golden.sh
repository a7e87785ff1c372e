#!/usr/bin/env bash
# Regenerates the golden images of the rendering tests (tests/data/golden) with the built
# studio. Run it after a deliberate change of the pictures, look at every image, then commit.
# The list here and tests/render/golden_cases.txt are the same cases.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
studio=${1:-$root/build/studio/studio}
out=$root/tests/data/golden
cd "$root"
mkdir -p "$out"
while IFS='|' read -r name args; do
  [ -z "$name" ] || [ "${name#\#}" != "$name" ] && continue
  eval "\"$studio\" $args -o \"$out/$name.png\"" >/dev/null
  echo "wrote $out/$name.png"
done <"$root/tests/render/golden_cases.txt"
