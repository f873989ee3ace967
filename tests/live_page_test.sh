#!/usr/bin/env bash
# The live lab's page (web/live/) in headless Chromium against `imubench live`, driven with real input events through
# the DevTools protocol (tests/live_cdp.py): under --lang fr with the rig's sketch, a drag of the roll slider's thumb
# turns the true roll in the HUD by more than 10° and changes the view; ArrowRight raises the yaw target; the page's
# self-test measures the input-to-state and input-to-screen latency (printed, and kept in OUT/latency.json); no
# console error, no failed request; the French labels; a screenshot OUT/live.png (1366x900). Then a server
# started with --listen (a token in its URL): every request of the page carries it (without it the server refuses),
# and the page works, in English, without a sketch. The page's files hold no network reference.
#   live_page_test.sh IMUBENCH SOURCE_DIR OUT_DIR
# LIVE_SERVER_CMD replaces "IMUBENCH live" (the page's development against tests/live_mock_server.py):
#   LIVE_SERVER_CMD="tests/live_mock_server.py" tests/live_page_test.sh - . /tmp/live_page
# Exit 77 (ctest: skipped) when no headless Chromium is installed, or no /usr/bin/python3 with python3-websocket.
set -u
bin="$1"
src="$2"
out="$3"
. "$(dirname "$0")/find_chromium.sh" "the live page not tested in a browser"
py=/usr/bin/python3
if ! [ -x "$py" ] || ! "$py" -c 'import websocket' 2>/dev/null; then
  echo "SKIP: no /usr/bin/python3 with the websocket module (apt-get install python3-websocket): the live page not tested"
  exit 77
fi
if [ -n "${LIVE_SERVER_CMD:-}" ]; then
  read -r -a server_cmd <<<"$LIVE_SERVER_CMD"
else
  server_cmd=("$bin" live)
fi
rm -rf "$out"
mkdir -p "$out/main" "$out/token"
fail=0
check() {  # check NAME COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}

# The server in its own session (its children too), stopped whatever happens.
server_pid=""
stop_server() {
  [ -n "$server_pid" ] || return 0
  kill -TERM -- "-$server_pid" 2>/dev/null
  for _ in $(seq 50); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL -- "-$server_pid" 2>/dev/null
  wait "$server_pid" 2>/dev/null
  server_pid=""
}
trap stop_server EXIT
trap 'exit 1' INT TERM

# start_server DIR ARGS...: the server on a free port; sets url (as printed when it has a token) once api/info answers.
url=""
start_server() {
  local dir="$1"
  shift
  local port
  port="$("$py" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
  setsid "${server_cmd[@]}" "$@" --no-browser --port "$port" >"$dir/server.out" 2>"$dir/server.err" &
  server_pid=$!
  url=""
  for _ in $(seq 450); do  # 45 s: a sketch is compiled first
    kill -0 "$server_pid" 2>/dev/null || break
    local printed
    printed="$(grep -Eo "https?://[^ ]*:$port/[^ ]*" "$dir/server.out" 2>/dev/null | head -n 1)"
    local try="${printed:-http://127.0.0.1:$port/}"
    if "$py" - "$try" <<'EOF' 2>/dev/null; then url="$try"; return 0; fi
import sys, urllib.parse, urllib.request
u = urllib.parse.urlsplit(sys.argv[1])
q = urllib.parse.parse_qs(u.query).get("token")
urllib.request.urlopen("http://%s/api/info%s" % (u.netloc, "?token=" + q[0] if q else ""), timeout=2).read()
EOF
    sleep 0.1
  done
  return 1
}
status_of() {  # status_of URL: the HTTP status of a GET
  "$py" - "$1" <<'EOF'
import sys, urllib.error, urllib.request
try:
    print(urllib.request.urlopen(sys.argv[1], timeout=5).status)
except urllib.error.HTTPError as e:
    print(e.code)
EOF
}

# The page's files: no network reference, and the loader's hash in the Content-Security-Policy is the loader's.
check "the page's files hold no network reference" bash -c "! grep -Eq 'https?://|(src|href)=\"//' '$src/web/live/index.html' '$src/web/live/live.js' '$src/web/live/live.css'"
check "the Content-Security-Policy's hash is the loader's" "$py" - "$src/web/live/index.html" <<'EOF'
import base64, hashlib, re, sys
page = open(sys.argv[1], encoding="utf-8").read()
loader = re.search(r"<script>(.*?)</script>", page, re.S).group(1)
digest = base64.b64encode(hashlib.sha256(loader.encode()).digest()).decode()
sys.exit(0 if "'sha256-%s'" % digest in page else "the loader's hash is sha256-%s" % digest)
EOF

# 1. French, the rig's sketch (LCD, serial monitor, push buttons), no token.
start_server "$out/main" --lang fr --sketch "$src/sketches/course/s10_2_platine"
check "the server answers api/info" test -n "$url"
if [ -n "$url" ]; then
  base="${url%%\?*}"
  check "GET / is web/live/index.html" bash -c "'$py' -c 'import sys,urllib.request; sys.stdout.buffer.write(urllib.request.urlopen(sys.argv[1]).read())' '$base' | cmp -s - '$src/web/live/index.html'"
  timeout 60 "$py" "$src/tests/live_cdp.py" --chrome "$chrome" --url "$url" --out "$out" --mode main --lang fr
  check "the page in Chromium (French, the sketch)" test $? -eq 0
else
  sed 's/^/    /' "$out/main/server.err" | tail -n 20
fi
stop_server

# 2. --listen: a token in the URL, every request refused without it; English, no sketch. 127.0.0.2 is this machine
# too (127/8 is the loopback), but not the default address: the server asks for its token.
start_server "$out/token" --lang en --listen 127.0.0.2
check "the server with --listen answers api/info" test -n "$url"
if [ -n "$url" ]; then
  check "with --listen the printed URL carries a token" grep -Eq '[?&]token=[0-9A-Fa-f]+' <<<"$url"
  base="${url%%\?*}"
  s1="$(status_of "$base")"
  s2="$(status_of "${base}api/info")"
  check "without the token: / and api/info refused ($s1, $s2)" bash -c "[[ '$s1' =~ ^40[13]$ && '$s2' =~ ^40[13]$ ]]"
  timeout 60 "$py" "$src/tests/live_cdp.py" --chrome "$chrome" --url "$url" --out "$out" --mode token --lang en
  check "the page in Chromium (English, with the token, no sketch)" test $? -eq 0
else
  sed 's/^/    /' "$out/token/server.err" | tail -n 20
fi
stop_server
exit $fail
