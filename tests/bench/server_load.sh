#!/usr/bin/env bash
# Load benchmark of `studio serve` on loopback with wrk (Debian): 50 connections for a
# bounded time each, against a server with its own temporary store, stopped at the end.
#   baseline  GET /api/v1/info (no store access): what the HTTP layer alone sustains
#   read      GET /api/v1/arenas/{id} of an AAC arena with its five demonstrations
#   edit      PATCH /api/v1/arenas/{id}: one arena per connection, each edit against the
#             revision the previous answer gave (so every edit is a real, stored revision)
# Usage: server_load.sh STUDIO [SECONDS]
set -euo pipefail
studio=$1
seconds=${2:-10}
connections=50
data=$(mktemp -d)
log=$(mktemp)
lua_dir=$(mktemp -d)
cleanup() {
  [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null || true
  rm -rf "$data" "$log" "$lua_dir"
}
trap cleanup EXIT

"$studio" serve --port 0 --data "$data" >"$log" 2>&1 &
pid=$!
for _ in $(seq 100); do grep -q 'http://' "$log" && break; sleep 0.1; done
port=$(grep -o '127.0.0.1:[0-9]*' "$log" | head -1 | cut -d: -f2)
base="http://127.0.0.1:$port"

for _ in $(seq $connections); do
  curl -sf -X POST "$base/api/v1/arenas" -d '{"preset": "aac"}' >/dev/null
done

# One wrk thread per connection, each editing the arena of its own number.
cat >"$lua_dir/edit.lua" <<'LUA'
local counter = 0
function setup(thread)
  counter = counter + 1
  thread:set("arena", counter)
end
function init(args)
  revision = 1
  seed = 0
end
function request()
  seed = seed + 1
  return wrk.format("PATCH", "/api/v1/arenas/" .. arena, {["If-Match"] = '"' .. revision .. '"'},
                    '{"mission": {"seed": ' .. seed .. '}}')
end
function response(status, headers, body)
  if status == 200 then revision = tonumber(string.match(headers["ETag"], "%d+")) end
end
LUA

run() {  # name, wrk arguments...
  local name=$1
  shift
  local out
  out=$(wrk --latency -d "${seconds}s" "$@")
  local rps p99 errors
  rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
  p99=$(echo "$out" | awk '$1 == "99%" {print $2}')
  errors=$(echo "$out" | awk '/Non-2xx/ {print $NF}')
  printf '%-9s %10s req/s   p99 %8s   non-2xx %s\n' "$name" "$rps" "$p99" "${errors:-0}"
  eval "rps_$name=$rps"
}

echo "studio serve on 127.0.0.1:$port, $connections connections, ${seconds} s per load, $(nproc) cores"
run baseline -t 2 -c $connections "$base/api/v1/info"
sleep 2
run read -t 2 -c $connections "$base/api/v1/arenas/1"
sleep 2
run edit -t $connections -c $connections -s "$lua_dir/edit.lua" "$base"
awk -v b="$rps_baseline" -v r="$rps_read" -v e="$rps_edit" \
  'BEGIN { printf "ratios to baseline: read %.2f, edit %.3f\n", r / b, e / b }'
revisions=$(curl -sf "$base/api/v1/arenas/1/revisions" | grep -o '"revision"' | wc -l)
echo "arena 1 has $revisions stored revisions"
