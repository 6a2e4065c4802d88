#!/usr/bin/env bash
# The README's HTTP section, run as written: its command block against a real
# `shelter serve` on a loopback port, so the front door cannot drift from the product. Only the
# program path, the store, the token file and the port are swapped for the test's own.
#   readme_http_test.sh README.md SHELTER_BINARY SOURCE_DIR
set -euo pipefail
readme=$1 shelter=$2 src=$3
work=$(mktemp -d)
trap 'kill "$server_pid" 2>/dev/null || true; rm -rf "$work"' EXIT
server_pid=0
fail() { echo "FAIL: $*" >&2; exit 1; }

# The block: the first ```sh fence after "## The HTTP API".
block=$(awk '/^## The HTTP API/ {on = 1} on && /^```sh/ {inb = 1; next} inb && /^```/ {exit} inb {print}' "$readme")
[ -n "$block" ] || fail "no sh block under '## The HTTP API' in $readme"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
echo "s3cret" > "$work/token"

# Join continued lines, then swap the machine-specific parts.
lines=()
while IFS= read -r line; do lines+=("$line"); done < <(
  printf '%s\n' "$block" | sed -e ':a' -e '/\\$/N; s/\\\n//; ta' |
    sed -e "s|~/.shelter-token|$work/token|g" -e "s|127.0.0.1:8080|127.0.0.1:$port|g" \
        -e "s|^shelter |$shelter |" -e "s|--db studies.db|--db $work/studies.db --port $port|" \
        -e 's|[[:space:]]*#.*$||')
[ "${#lines[@]}" -ge 5 ] || fail "expected a serve line and at least 4 curl lines, got ${#lines[@]}"

cd "$src"
outputs=()
for cmd in "${lines[@]}"; do
  [ -n "${cmd// /}" ] || continue
  if [[ "$cmd" == *" serve "* ]]; then
    eval "exec ${cmd%&}" > "$work/serve.log" 2>&1 &  # exec: $! is the server itself
    server_pid=$!
    for _ in $(seq 100); do
      curl -s "http://127.0.0.1:$port/api/health" > /dev/null 2>&1 && break
      sleep 0.1
    done
    curl -s "http://127.0.0.1:$port/api/health" > /dev/null || fail "server did not start: $(cat "$work/serve.log")"
    continue
  fi
  [[ "$cmd" == curl* ]] || fail "unexpected command in the README block: $cmd"
  if [[ "$cmd" == *"-X POST"* ]]; then
    out=$(eval "$cmd") || fail "$cmd"
    echo "$out" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["id"] == 1 and d["created"], d' ||
      fail "the POST did not create study 1: $out"
    for _ in $(seq 600); do  # the README's GETs read a finished study
      status=$(curl -s "http://127.0.0.1:$port/api/studies/1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["status"])')
      [ "$status" = complete ] && break
      sleep 0.2
    done
    [ "$status" = complete ] || fail "study 1 is $status, not complete"
    continue
  fi
  out=$(eval "$cmd") || fail "$cmd"
  outputs+=("$cmd"$'\n'"$out")
  [ -n "$out" ] || fail "no output from: $cmd"
  case "$cmd" in
    *series.csv*) echo "$out" | head -1 | grep -q '^trial,t,front_x' || fail "series.csv has no trial,t,front_x columns: $(echo "$out" | head -2)" ;;
    *series\?names=front_x*) echo "$out" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert "front_x" in json.dumps(d), d' || fail "no front_x series: $out" ;;
    *trials\?after=*) echo "$out" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert isinstance(d["trials"], list), d' || fail "no trials list: $out" ;;
    *api/studies/1) echo "$out" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["status"] == "complete" and "progress" in d, d' || fail "study view: $out" ;;
    *) echo "$out" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert "error" not in d, d' || fail "an error or not JSON: $out" ;;
  esac
done
echo "README HTTP block: ${#lines[@]} commands ran against a real server on port $port"
