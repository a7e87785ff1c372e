#!/usr/bin/env bash
# Installs what is missing, builds the studio and runs it. Without arguments it serves the web
# studio on http://127.0.0.1:8080 with its SQLite store in studio-data/ (Ctrl-C stops it);
# arguments go to the studio instead (e.g. `presets`, `simulate ...`, `serve --port 9000`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" build
if [ $# -eq 0 ]; then
  exec "$root/build/studio/studio" serve --host 127.0.0.1 --port 8080 --data "$root/studio-data"
fi
exec "$root/build/studio/studio" "$@"
