#!/usr/bin/env bash
# imubench live through its JSON API, as the page uses it (docs/live.md): the server binds 127.0.0.1 only; simulated time
# keeps to the wall clock within 5 %; roll set to 30 deg brings the truth within 1 deg and madgwick within 3 deg in 3 s;
# the planner keeps the hand's limits (180 deg/s, 3600 deg/s^2); a recording is written as a scenario and a run
# directory, and `imubench run` of that scenario gives the live truth again (roll and pitch within 0.1 deg); bad
# requests get 400 with a message and the server lives on; another address needs the URL's token; Ctrl-C ends it with 0.
#   live_api_test.sh IMUBENCH SOURCE_DIR OUT_DIR
set -u
bin="$1"
src="$2"
out="$3"
py=/usr/bin/python3
command -v curl >/dev/null || { echo "SKIP: no curl"; exit 77; }
[ -x "$py" ] || { echo "SKIP: no /usr/bin/python3"; exit 77; }
rm -rf "$out"
mkdir -p "$out"
fail=0
check() {  # check NAME COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done' EXIT
# start NAME ARGS...: the lab on a free port; sets port and pid, waits for /api/info.
start() {
  local name="$1"
  shift
  "$bin" live --no-browser --port 0 "$@" >"$out/$name.out" 2>"$out/$name.err" &
  pid=$!
  pids+=("$pid")
  port=""
  for _ in $(seq 1 300); do
    port=$(grep -o '127\.0\.0\.1:[0-9]*\|0\.0\.0\.0:[0-9]*' "$out/$name.out" 2>/dev/null | head -1 | cut -d: -f2)
    [ -n "$port" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
}
json() {  # json EXPRESSION < JSON: prints the Python expression of the parsed document j
  "$py" -c "import json, sys; j = json.load(sys.stdin); print($1)"
}
api() { curl -s --max-time 30 "http://127.0.0.1:$port$1" "${@:2}"; }
post() { curl -s --max-time 60 -o "$out/body" -w '%{http_code}' -H 'Content-Type: application/json' -X POST "http://127.0.0.1:$port$1" --data-binary "$2"; }

start main --out "$out/rec"
check "the lab starts and prints its URL" test -n "$port"
[ -n "$port" ] || { cat "$out/main.err"; exit 1; }
check "GET /api/info: the rig's three joints" \
  test "$(api /api/info | json '",".join(x["name"] for x in j["joints"])')" = "yaw,roll,pitch"
# Bound to 127.0.0.1 only: the listening socket's address, and no answer on this machine's other addresses.
check "the socket listens on 127.0.0.1 only" \
  bash -c "ss -ltn | awk '{print \$4}' | grep -q '^127\.0\.0\.1:$port\$' && ! ss -ltn | awk '{print \$4}' | grep -Eq '^(0\.0\.0\.0|\*|\[::\]):$port\$'"
other=$(hostname -I 2>/dev/null | tr ' ' '\n' | grep -v '^127\.' | grep -v ':' | head -1)
if [ -n "$other" ]; then
  check "no answer on $other" bash -c "! curl -s --max-time 3 http://$other:$port/api/info >/dev/null"
fi
# Real time: simulated seconds per wall second over 3 s.
a=$(api /api/state | json 'j["t_s"]'); wa=$(date +%s.%N)
sleep 3
b=$(api /api/state | json 'j["t_s"]'); wb=$(date +%s.%N)
ratio=$("$py" -c "print(($b - $a) / ($wb - $wa))")
echo "     simulated/wall over 3 s: $ratio"
check "time advances at real time within 5 %" "$py" -c "import sys; sys.exit(not abs($ratio - 1) < 0.05)"
check "realtime_factor says so too" \
  "$py" -c "import sys, json; sys.exit(not abs(json.loads(sys.argv[1])['realtime_factor'] - 1) < 0.05)" "$(api /api/state)"
# Roll to 30 deg: the truth follows within 1 deg and madgwick within 3 deg after 3 s.
check "POST /api/target roll 30" test "$(post /api/target '{"joints": {"roll": 30}}')" = 200
sleep 3
api /api/state >"$out/state.json"
holds() {  # holds EXPRESSION: true when the expression of the saved state j is
  "$py" -c "import json, sys; j = json.load(open(sys.argv[1])); sys.exit(not ($1))" "$out/state.json"
}
check "truth roll within 1 deg of 30 after 3 s" holds 'abs(j["truth"]["roll_deg"] - 30) < 1'
check "madgwick roll within 3 deg of 30 after 3 s" holds 'abs(j["estimates"]["madgwick"]["roll_deg"] - 30) < 3'
check "the joint reads 30 deg too" holds 'abs(j["joints"]["roll"] - 30) < 1'
check "pitch and yaw stayed at 0" holds 'abs(j["truth"]["pitch_deg"]) < 0.5 and abs(j["truth"]["yaw_deg"]) < 0.5' 
# A recording: pitch and yaw moved, a shake, then stop.
check "POST /api/record start" test "$(post /api/record '{"action": "start"}')" = 200
sleep 0.3
post /api/target '{"joints": {"pitch": -40, "yaw": 60}}' >/dev/null
sleep 2.5
check "POST /api/impulse shake" test "$(post /api/impulse '{"kind": "shake"}')" = 200
sleep 2.2
post /api/target '{"joints": {"roll": -20}}' >/dev/null
sleep 1.5
check "POST /api/record stop" test "$(post /api/record '{"action": "stop"}')" = 200
cp "$out/body" "$out/stop.json"
cat "$out/stop.json"; echo
run_dir=$(json 'j["run_dir"]' <"$out/stop.json")
scen=$(json 'j["scenario"]' <"$out/stop.json")
for f in truth.csv imu.csv estimates.csv report.html scenario.yaml live_truth.csv; do
  check "the recording's run directory has $f" test -s "$run_dir/$f"
done
check "its scenario is a file" test -s "$scen"
check "the recorded motion has the shake (a sine segment)" grep -q 'sine:' "$scen"
# The planner's limits, read back from the segments it wrote: every rate within 180 deg/s and every change of rate
# from one 20 ms tick to the next within 3600 deg/s^2 x 20 ms / 1.875 (the driver's smootherstep edge peaks at 15/8).
check "the recorded rates keep the hand's limits" "$py" - "$scen" <<'EOF'
import re, sys
prev = {}
ok = True
for line in open(sys.argv[1]):
    m = re.match(r"\s*- \{rate: \{(.*)\}, for_s: ([0-9.e-]+)\}", line)
    if line.strip().startswith("- {hold_s"):
        now = {}
    elif m:
        now = {k.strip(): float(v) for k, v in (kv.split(":") for kv in m.group(1).split(","))}
    else:
        prev = {}
        continue
    for k in set(now) | set(prev):
        if abs(now.get(k, 0)) > 180 + 1e-9 or abs(now.get(k, 0) - prev.get(k, 0)) > 3600 * 0.02 / 1.875 + 1e-6:
            print(line.strip(), prev)
            ok = False
    prev = now
sys.exit(not ok)
EOF
# imubench run of the recorded scenario, against the truth as it happened live.
"$bin" run "$scen" --no-video --out "$out/rerun" >/dev/null 2>"$out/rerun.err"
check "imubench run of the recorded scenario exits 0" test $? -eq 0
check "its truth is the live truth: roll and pitch within 0.1 deg, row by row" "$py" - "$run_dir/live_truth.csv" "$out/rerun/truth.csv" <<'EOF'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and len(a) > 5000, (len(a), len(b))
worst = {k: max(abs(float(x[k]) - float(y[k])) for x, y in zip(a, b)) for k in ("roll_deg", "pitch_deg", "yaw_deg")}
moved = max(abs(float(x["pitch_deg"])) for x in a)
print("     replay vs live, max |difference|:", worst, "; pitch reached", moved)
sys.exit(not (worst["roll_deg"] < 0.1 and worst["pitch_deg"] < 0.1 and moved > 35))
EOF
check "the truth's joint rates stay within 180 deg/s (the shake's sine aside)" "$py" - "$out/rerun/truth.csv" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
# yaw is never shaken: its rate is the planner's alone
w = [abs(float(b["joint_yaw_deg"]) - float(a["joint_yaw_deg"])) / (float(b["t_s"]) - float(a["t_s"])) for a, b in zip(rows, rows[1:])]
print("     peak yaw joint rate:", max(w))
sys.exit(not max(w) < 185)
EOF
# A recording stopped while the rig still turns: its motion runs to the stop's tick (the re-run follows it to the end).
post /api/record '{"action": "start"}' >/dev/null
sleep 0.2
post /api/target '{"joints": {"yaw": 170}}' >/dev/null
sleep 0.5
check "a record stop while moving" test "$(post /api/record '{"action": "stop"}')" = 200
check "its re-run ends where the live rig was (replay_max_dev_deg < 0.1)" "$py" -c "import json, sys; j = json.load(open(sys.argv[1])); print('     stopped moving:', j['replay_max_dev_deg'], 'deg'); sys.exit(not j['replay_max_dev_deg'] < 0.1)" "$out/body"
# A page of another site: refused (its Host, its Origin, a POST that is not JSON).
check "another Host: 403" test "$(curl -s -o /dev/null -w '%{http_code}' -H "Host: evil.example:$port" "http://127.0.0.1:$port/api/state")" = 403
check "another Origin: 403" test "$(curl -s -o /dev/null -w '%{http_code}' -H 'Origin: http://evil.example' -H 'Content-Type: application/json' -X POST --data '{"joints": {"yaw": 5}}' "http://127.0.0.1:$port/api/target")" = 403
check "a text/plain POST: 400" test "$(curl -s -o /dev/null -w '%{http_code}' -H 'Content-Type: text/plain' -X POST --data '{"joints": {"yaw": 5}}' "http://127.0.0.1:$port/api/target")" = 400
check "an unknown path: 404 with a message" bash -c "curl -s http://127.0.0.1:$port/nope | grep -q '\"error\"'"
# Bad requests: 400 with a message, and the server still answers.
bad() {  # bad NAME PATH BODY
  local code
  code=$(post "$2" "$3")
  check "$1 -> 400 with a message" bash -c "[ '$code' = 400 ] && grep -q '\"error\"' '$out/body'"
}
bad "unknown joint" /api/target '{"joints": {"elbow": 3}}'
bad "NaN" /api/target '{"joints": {"roll": NaN}}'
bad "a string for a number" /api/target '{"joints": {"roll": "nan"}}'
bad "out of range" /api/target '{"joints": {"roll": 1000}}'
bad "malformed JSON" /api/target '{"joints": {"roll": 3'
bad "not an object" /api/target '[1, 2]'
bad "the buttons without a sketch" /api/press '{"pin": 4}'
bad "an unknown impulse" /api/impulse '{"kind": "kick"}'
bad "an unknown record action" /api/record '{"action": "pause"}'
bad "stop without a recording" /api/record '{"action": "stop"}'
big=$("$py" -c "print('{\"joints\": {\"roll\": 1' + ' ' * 20000 + '}}')")
bad "a body over 16 KiB" /api/target "$big"
check "the message names the joint" grep -q "elbow" <(post /api/target '{"joints": {"elbow": 3}}' >/dev/null; cat "$out/body")
check "the server lives on after them" test "$(api /api/info | json 'j["setup"]')" = rig
check "GET /api/frame.jpg is a JPEG" bash -c "curl -s --max-time 10 http://127.0.0.1:$port/api/frame.jpg | head -c 3 | od -An -tx1 | grep -q 'ff d8 ff'"
check "GET /api/stream sends states" bash -c "curl -s --max-time 1 http://127.0.0.1:$port/api/stream | grep -c '^data: {' | awk '{exit !(\$1 >= 10)}'"
check "GET / is the page" bash -c "curl -s http://127.0.0.1:$port/ | grep -q '<html'"
kill -INT "$pid"
wait "$pid"
check "Ctrl-C ends it with exit 0" test $? -eq 0

# The hand: six pose coordinates; its recording is a pose trajectory the re-run follows exactly.
start hand "$src/scenarios/hand_slow_rotation.yaml" --no-view --out "$out/rec_hand"
check "the hand's coordinates" test "$(api /api/info | json '",".join(x["name"] for x in j["joints"])')" = "x,y,z,roll,pitch,yaw"
post /api/record '{"action": "start"}' >/dev/null
post /api/target '{"joints": {"roll": 30, "yaw": 50, "x": 0.1}}' >/dev/null
sleep 2.5
api /api/state >"$out/state.json"
check "the hand's truth: roll 30 and yaw 50 within 1 deg" holds 'abs(j["truth"]["roll_deg"] - 30) < 1 and abs(j["truth"]["yaw_deg"] - 50) < 1'
check "a hand's record stop" test "$(post /api/record '{"action": "stop"}')" = 200
hscen=$(json 'j["scenario"]' <"$out/body")
hdir=$(json 'j["run_dir"]' <"$out/body")
check "the hand's recording is a pose trajectory" grep -q 'trajectory: {file: recording-1.pose.csv' "$hscen"
"$bin" run "$hscen" --no-video --out "$out/rerun_hand" >/dev/null 2>"$out/rerun_hand.err"
check "the hand's re-run: its truth is the live truth within 0.001 deg" "$py" - "$hdir/live_truth.csv" "$out/rerun_hand/truth.csv" <<'EOF'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and len(a) > 2000, (len(a), len(b))
worst = max(abs(float(x[k]) - float(y[k])) for x, y in zip(a, b) for k in ("roll_deg", "pitch_deg", "yaw_deg"))
print("     hand replay vs live, max |difference|:", worst)
sys.exit(not worst < 0.001)
EOF
kill -INT "$pid"
wait "$pid"

# A machine that cannot keep up (1.5 ms of extra work per 1 ms step): the state says so and time slows, never jumps.
IMUBENCH_LIVE_LOAD_US=1500 start slow --no-view --out "$out/rec_slow"
sleep 2
for i in $(seq 1 10); do api /api/state | json 'j["t_s"]'; sleep 0.2; done >"$out/slow_t.txt"
api /api/state >"$out/state.json"
echo "     under load: $(json '"realtime_factor %.3f, keeping_up %s" % (j["realtime_factor"], j["keeping_up"])' <"$out/state.json")"
check "under load the state says it cannot keep up" holds 'not j["keeping_up"] and 0.2 < j["realtime_factor"] < 0.8'
check "under load time slows and never jumps (steps of 0.2 s wall advance less than 0.2 s)" \
  "$py" -c "import sys; t = [float(x) for x in open(sys.argv[1])]; d = [b - a for a, b in zip(t, t[1:])]; print('     steps:', ['%.3f' % x for x in d]); sys.exit(not (all(0 < x < 0.2 for x in d)))" "$out/slow_t.txt"
kill -INT "$pid"
wait "$pid"

# Another address: the URL's token is needed for every request.
start token --listen 0.0.0.0 --no-view
check "--listen 0.0.0.0 prints a URL with a token" grep -q 'token=[0-9a-f]\{32\}' "$out/token.out"
tok=$(grep -o 'token=[0-9a-f]*' "$out/token.out" | cut -d= -f2)
check "without the token: 403" test "$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/api/info")" = 403
check "with a wrong token: 403" test "$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/api/info?token=00")" = 403
check "with the token: 200" test "$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/api/info?token=$tok")" = 200
kill -INT "$pid"
wait "$pid"

# A recordings' folder that cannot be written: one error before the lab starts.
: >"$out/a_file"
timeout 20 "$bin" live --no-browser --port 0 --no-view --out "$out/a_file/sub" >/dev/null 2>"$out/badout.err"
code=$?
check "an unwritable --out: exit 2 and the folder named" bash -c "[ $code = 2 ] && grep -q -- '--out $out/a_file/sub' '$out/badout.err'"

# A port already taken: one clear error and exit 2.
"$bin" live --no-browser --port "$port" --no-view >/dev/null 2>"$out/taken.err" &
p1=$!; pids+=("$p1")
sleep 1.5
timeout 20 "$bin" live --no-browser --port "$port" --no-view >/dev/null 2>"$out/taken2.err"
code=$?
check "a taken port: exit 2 and the port named" bash -c "[ $code = 2 ] && grep -q -- '--port $port' '$out/taken2.err'"
kill -INT "$p1" 2>/dev/null
wait "$p1" 2>/dev/null
exit $fail
