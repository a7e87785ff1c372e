#!/usr/bin/env bash
# The desktop window for real: studio-desktop under Xvfb (Debian's xvfb-run, GLX through
# Mesa), driven by a script of clicks, keys, Demo and Build, then the written .argos read back.
# Usage: run_window.sh STUDIO_DESKTOP STUDIO SOURCE_DIR. Exit 77 (skipped) without xvfb-run.
set -euo pipefail
desktop=$1 studio=$2 src=$3
command -v xvfb-run >/dev/null || { echo "run_window.sh: xvfb-run is needed (scripts/setup.sh --tests installs xvfb)" >&2; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts=${ARTIFACTS:-$(dirname "$desktop")/../desktop-artifacts}
mkdir -p "$artifacts"
timeout 120 xvfb-run -a -s "-screen 0 1280x800x24" "$desktop" --script "$src/tests/desktop/build_in_window.script" --out "$work" \
  --screenshot "$artifacts/window.png"
"$studio" import "$work/window_arena.argos" -o "$work/arena.json" >/dev/null
fail=0
check() { if grep -qF -- "$1" "$work/arena.json"; then :; else echo "FAIL: $2"; fail=1; fi; }
check '"center": [0.0, 0.6], "diameter": 0.3, "color": "black"' "the disk placed at (0, 0.6)"
check '"position": [0.3, -1.0]' "the light placed at (0, -1) and dragged to (0.3, -1)"
check '"name": "three on black"' "the demonstration saved with Demo"
# The obstacle was deleted, then restored by Ctrl+Z.
check '"length": 0.3,' "the obstacle deleted, then restored by Ctrl+Z"
robots=$(sed -n '/"demonstrations"/,$p' "$work/arena.json" | grep -c '"heading_deg"')
[ "$robots" = 3 ] || { echo "FAIL: the demonstration has $robots robots, not 3"; fail=1; }
# Save JSON wrote the same arena the .argos holds.
"$studio" validate "$work/window_arena.json" >/dev/null 2>&1 || { echo "FAIL: the saved JSON does not read"; fail=1; }
diff <(grep -E '"(center|position)"' "$work/window_arena.json") <(grep -E '"(center|position)"' "$work/arena.json") >/dev/null ||
  { echo "FAIL: the saved JSON differs from the built .argos"; fail=1; }
# The window's own last frame: a PNG of its size (kept in $artifacts for a look).
[ "$(head -c 8 "$artifacts/window.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: no screenshot of the window"; fail=1; }
[ $fail -eq 0 ] && echo "the window built the arena as scripted (its last frame: $artifacts/window.png)"
exit $fail
