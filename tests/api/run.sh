#!/usr/bin/env bash
# The REST API against docs/openapi.yaml: installs @redocly/cli, ajv and yaml from the npm
# registry (npm ci, from package-lock.json), lints the description with redocly's recommended
# rules, then checks a real studio serve's answers against it (contract.test.mjs).
# Usage: tests/api/run.sh STUDIO_BINARY
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
studio=$(realpath "$1")
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "tests/api: node and npm are needed (scripts/setup.sh --tests installs them)" >&2
  exit 77
fi
cd "$here"
if [ ! -d node_modules/ajv ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
echo "== redocly lint docs/openapi.yaml"
# redocly asks for a newer Node.js than Debian 12's in a banner; the lint itself runs.
./node_modules/.bin/redocly lint --format stylish ../../docs/openapi.yaml 2>&1 | grep -v '[║╔╚]'
echo "== the server's answers against docs/openapi.yaml"
STUDIO=$studio exec node --test contract.test.mjs
