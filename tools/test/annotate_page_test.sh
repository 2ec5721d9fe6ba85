#!/usr/bin/env bash
# The annotation page end to end: `switchit --sim --write-reference` makes a panel with its
# reference capture in a database, `switchit annotate` serves it, headless Chromium draws and
# saves a zone (annotate_page_test.cjs), and `switchit export` finds it in the database.
set -uo pipefail
tool="$1"; script="$2"; modules="$3"
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x /usr/bin/chromium ] || fail "Debian's chromium is not installed (run tools/setup.sh)"
[ -d "$modules/playwright-core" ] || fail "playwright-core is not in $modules (run tools/setup.sh: npm ci in tools/web)"
tmp="$TEST_TMPDIR"
out="${TEST_UNDECLARED_OUTPUTS_DIR:-$tmp}"
"$tool" --sim --write-reference "$tmp/ref" --db "$tmp/panels.sqlite" --panel wall > "$tmp/ref.out" 2>&1 ||
  fail "writing the reference failed: $(cat "$tmp/ref.out")"
"$tool" annotate --db "$tmp/panels.sqlite" --port 0 > "$tmp/server.out" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null' EXIT
url=""
for _ in $(seq 1 100); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$tmp/server.out" || true)
  [ -n "$url" ] && break
  kill -0 $server 2>/dev/null || fail "the server exited: $(cat "$tmp/server.out")"
  sleep 0.1
done
[ -n "$url" ] || fail "the server did not say where it listens: $(cat "$tmp/server.out")"
HOME="$tmp" NODE_PATH="$modules" node "$script" "$url" "$out/annotate_page.png" || fail "the browser test failed"
kill $server; wait $server 2>/dev/null
"$tool" export --db "$tmp/panels.sqlite" > "$tmp/export.json" || fail "export failed"
grep -q '"id": "door"' "$tmp/export.json" || fail "the database lacks button 'door': $(cat "$tmp/export.json")"
grep -A1 '"id": "door"' "$tmp/export.json" | grep -q '"operation": "momentary"' ||
  fail "the refused save reached the database (door is not momentary): $(cat "$tmp/export.json")"
echo PASS
