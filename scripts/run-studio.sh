#!/usr/bin/env bash
# Installs what is missing, builds the studio and runs it. Arguments go to the studio;
# without any it lists the mission presets and the commands.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" build
if [ $# -eq 0 ]; then
  "$root/build/studio/studio" presets
  echo
  exec "$root/build/studio/studio" --help
fi
exec "$root/build/studio/studio" "$@"
