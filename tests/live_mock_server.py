#!/usr/bin/python3
"""A stand-in for `imubench live`, for developing and testing the live page (web/live/) without the simulation.

Python's standard library only. It serves web/live/ and dygraphs exactly where the real server does and implements the
same JSON API (GET /api/info, /api/state, /api/stream, /api/frame.jpg; POST /api/target, /api/press, /api/impulse,
/api/record) with a fake physics: each joint follows its target at a bounded rate (90 deg/s), the true angles are the
rig's joints, the "estimators" are a noisy and a lagging copy of them, a fake sketch prints "roulis:..,tangage:.." at
10 Hz and writes the LCD. The frames are pre-made JPEGs (one ffmpeg call at start-up) chosen by the rounded pose, so
the image changes when the pose does.

    live_mock_server.py [SCENARIO] [--sketch PATH] [--port N] [--no-browser] [--lang fr|en] [--listen ADDR]
                        [--setup rig|table|motor_bench|hand|wedge] [--slow FACTOR] [--token HEX]

The command line is the real one's (SCENARIO and --sketch only choose the setup and whether a sketch "runs"); --slow
makes simulated time run at FACTOR x real time (keeping_up false below 0.95); --token forces a token without --listen.
"""

import argparse
import collections
import json
import math
import os
import random
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlparse

HERE = os.path.dirname(os.path.abspath(__file__))
WEB = os.path.join(os.path.dirname(HERE), "web", "live")
DYGRAPHS = os.environ.get("IMUBENCH_DYGRAPHS_DIR", "/usr/share/javascript/dygraphs")
MAX_BODY = 64 * 1024
FRAME_IMAGES = 72

SETUPS = {
    "rig": [("yaw", "deg", -180, 180, 0.5), ("roll", "deg", -90, 90, 0.5), ("pitch", "deg", -180, 180, 0.5)],
    "table": [("x", "m", -0.3, 0.3, 0.005), ("y", "m", -0.3, 0.3, 0.005), ("yaw", "deg", -180, 180, 0.5)],
    "motor_bench": [("yaw", "deg/s", -720, 720, 5)],
    "hand": [("x", "m", -0.3, 0.3, 0.001), ("y", "m", -0.3, 0.3, 0.001), ("z", "m", -0.3, 0.3, 0.001),
             ("roll", "deg", -90, 90, 0.5), ("pitch", "deg", -180, 180, 0.5), ("yaw", "deg", -180, 180, 0.5)],
    "wedge": [],
}
RATE = {"deg": 90.0, "m": 0.2, "deg/s": 180.0}  # each unit's bounded speed toward the target (per second)
DESCRIPTIONS = {
    "rig": ("The course's three-gimbal rig, moved by hand.", "La platine à trois cardans du cours, déplacée à la main."),
    "table": ("The board on the table: slide it and turn it.", "La carte sur la table : faites-la glisser et tourner."),
    "motor_bench": ("The motor bench: choose the turntable's speed.", "Le banc moteur : choisissez la vitesse du plateau."),
    "hand": ("The board in a hand: turn it and move it.", "La carte dans une main : tournez-la et déplacez-la."),
    "wedge": ("The board on a 45 degree wedge.", "La carte sur un coin à 45°."),
}


def euler_quaternion(roll, pitch, yaw):
    """R = Rz(yaw) Rx(roll) Ry(pitch) (the course's convention) as a Hamilton quaternion [w, x, y, z], w >= 0."""
    def axis(a, k):
        h = math.radians(a) / 2
        q = [math.cos(h), 0.0, 0.0, 0.0]
        q[k] = math.sin(h)
        return q

    def mul(a, b):
        w1, x1, y1, z1 = a
        w2, x2, y2, z2 = b
        return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]

    q = mul(mul(axis(yaw, 3), axis(roll, 1)), axis(pitch, 2))
    return [round(c, 6) for c in (q if q[0] >= 0 else [-c for c in q])]


def wrap180(a):
    return (a + 180.0) % 360.0 - 180.0


class Bad(Exception):
    """A request refused with 400 and this message."""


class Sim:
    """The fake bench: joints, truth, sensors, a fake sketch, frames. Every field is guarded by `lock`."""

    def __init__(self, args, frames):
        self.lock = threading.Lock()
        self.args = args
        self.setup = args.setup
        self.sketch = args.sketch is not None
        self.fr = args.lang == "fr"
        self.joints = [{"name": n, "unit": u, "min": lo, "max": hi, "step": st, "value": 0} for n, u, lo, hi, st in SETUPS[self.setup]]
        self.pos = {j["name"]: 0.0 for j in self.joints}
        self.target = dict(self.pos)
        self.t = 0.0
        self.yaw_turned = 0.0  # the motor bench's integrated yaw
        self.lag = {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}
        self.shake_until = self.tap_until = -1.0
        self.calibrate_until = 2.0
        self.serial = collections.deque(maxlen=50)
        self.serial_values = collections.deque(maxlen=50)
        self.serial_total = 0
        self.next_line = 0.5
        self.frames = frames
        self.frame_n = 0
        self.frame_image = 0
        self.frame_t = 0.0
        self.next_frame = 0.0
        self.recording_since = None
        self.factor_window = collections.deque()
        self.rng = random.Random(1)
        if self.sketch:
            self.print_line("Centrale prête à fonctionner ! ")

    def info(self):
        fr = self.fr
        return {
            "setup": self.setup, "scenario": self.args.scenario or "live_" + self.setup,
            "description": DESCRIPTIONS[self.setup][1 if fr else 0], "lang": "fr" if fr else "en",
            "joints": self.joints, "estimators": ["accel_tilt", "madgwick"], "sketch": self.sketch,
            "buttons": [{"pin": 4, "label": "D4 recalibrer" if fr else "D4 recalibrate"},
                        {"pin": 5, "label": "D5 filtre" if fr else "D5 filter"}] if self.sketch else [],
            "impulses": ["shake", "tap"], "frame": {"width": 640, "height": 480, "hz": 25, "enabled": True},
            "token_required": self.args.token is not None,
        }

    def print_line(self, text):
        values = {}
        for part in text.replace(" ", ",").split(","):
            label, sep, number = part.partition(":")
            if sep:
                try:
                    values[label] = float(number)
                except ValueError:
                    pass
        self.serial.append(text)
        self.serial_values.append(values)
        self.serial_total += 1

    def truth(self):
        p = self.pos
        if self.setup in ("rig", "hand"):
            roll, pitch, yaw = p["roll"], p["pitch"], p["yaw"]
        elif self.setup == "table":
            roll, pitch, yaw = 0.0, 0.0, p["yaw"]
        elif self.setup == "motor_bench":
            roll, pitch, yaw = 0.0, 0.0, wrap180(self.yaw_turned)
        else:
            roll, pitch, yaw = 0.0, 45.0, 0.0
        if self.t < self.shake_until:
            roll += 4.0 * math.sin(2 * math.pi * 6 * self.t) * (self.shake_until - self.t)
        return roll, pitch, yaw

    def step(self, dt):
        """Advance dt seconds of simulated time."""
        self.t += dt
        for j in self.joints:
            n = j["name"]
            d = self.target[n] - self.pos[n]
            self.pos[n] += max(-RATE[j["unit"]] * dt, min(RATE[j["unit"]] * dt, d))
        if self.setup == "motor_bench":
            self.yaw_turned += self.pos["yaw"] * dt
        roll, pitch, yaw = self.truth()
        a = min(1.0, dt / 0.3)
        for k, v in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
            self.lag[k] += a * (v - self.lag[k]) if k != "yaw" else a * wrap180(v - self.lag[k])
        if self.sketch and self.t >= self.next_line:
            self.next_line += 0.1
            acc = self.accel(roll, pitch)
            self.print_line("roulis:%.1f,tangage:%.1f,roulis_acc:%.1f" % (roll, pitch, acc[0]))
        if self.t >= self.next_frame:  # the "renderer": 25 frames a second, the image chosen by the pose
            self.next_frame += 0.04
            self.frame_n += 1
            self.frame_t = self.t
            self.frame_image = (round(roll / 5) * 7 + round(pitch / 5) * 13 + round(yaw / 5)) % len(self.frames)

    def accel(self, roll, pitch):
        noise = 3.0 if self.t < self.tap_until or self.t < self.shake_until else 0.3
        return roll + self.rng.gauss(0, noise), pitch + self.rng.gauss(0, noise)

    def state(self, factor):
        roll, pitch, yaw = self.truth()
        acc = self.accel(roll, pitch)
        lcd = lcd_rgb = None
        if self.sketch:
            if self.t < self.calibrate_until:
                lcd = ["Etalonnage...".ljust(16), " " * 16]
            else:
                lcd = [("R %4.0f %4.0f" % (roll, acc[0])).ljust(16)[:16], ("T %4.0f %4.0f" % (pitch, acc[1])).ljust(16)[:16]]
            lcd_rgb = [0, 80, 160]
        warnings = []
        if self.setup == "rig" and abs(roll) > 85:
            warnings.append("ROULIS près de ±90° : blocage de cardan" if self.fr else "roll near ±90°: gimbal lock")
        return {
            "t_s": round(self.t, 4), "realtime_factor": round(factor, 3), "keeping_up": factor >= 0.95,
            "calibrating": self.t < self.calibrate_until, "frame": self.frame_n,
            "truth": {"roll_deg": roll, "pitch_deg": pitch, "yaw_deg": yaw, "q": euler_quaternion(roll, pitch, yaw)},
            "joints": dict(self.pos), "targets": dict(self.target),
            "accel": {"roll_deg": acc[0], "pitch_deg": acc[1]},
            "pots": {"roll_deg": round(roll), "pitch_deg": round(pitch)} if self.setup == "rig" else None,
            "estimates": {"accel_tilt": {"roll_deg": acc[0], "pitch_deg": acc[1], "yaw_deg": None},
                          "madgwick": {"roll_deg": self.lag["roll"], "pitch_deg": self.lag["pitch"], "yaw_deg": self.lag["yaw"]}},
            "lcd": lcd, "lcd_rgb": lcd_rgb, "serial": list(self.serial), "serial_total": self.serial_total,
            "serial_values": list(self.serial_values), "recording": self.recording_since is not None,
            "record_t_s": round(self.t - self.recording_since, 3) if self.recording_since is not None else None,
            "warnings": warnings, "sketch": self.sketch_angles(),
        }

    def sketch_angles(self):
        """The angles the fake sketch last printed (its "roulis" and "tangage"), and the truth then (its convention)."""
        if not self.sketch or not self.serial_values or "roulis" not in self.serial_values[-1]:
            return None
        v = self.serial_values[-1]
        return {"convention": "choice1", "t_s": round(self.t, 3),
                "printed": {"roll_deg": v["roulis"], "pitch_deg": v["tangage"], "yaw_deg": None},
                "truth": {"roll_deg": v["roulis"], "pitch_deg": v["tangage"], "yaw_deg": None}}

    # The POSTs: each returns the reply's JSON or raises Bad.
    def set_targets(self, body):
        joints = body.get("joints") if isinstance(body, dict) else None
        if not isinstance(joints, dict) or not joints:
            raise Bad('expected {"joints": {NAME: VALUE, ...}}')
        known = {j["name"]: j for j in self.joints}
        for name, v in joints.items():
            if name not in known:
                raise Bad("unknown joint '%s' (this setup has: %s)" % (name, ", ".join(known) or "none"))
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise Bad("joint '%s': not a finite number" % name)
            j = known[name]
            if not j["min"] <= v <= j["max"]:
                raise Bad("joint '%s': %g out of range [%g, %g]" % (name, v, j["min"], j["max"]))
        self.target.update({k: float(v) for k, v in joints.items()})
        return {"ok": True, "targets": dict(self.target)}

    def press(self, body):
        pins = [b["pin"] for b in self.info()["buttons"]]
        pin = body.get("pin") if isinstance(body, dict) else None
        hold = body.get("hold_s", 0.3) if isinstance(body, dict) else None
        if pin not in pins:
            raise Bad("no push button on pin %r (buttons: %s)" % (pin, ", ".join(map(str, pins)) or "none"))
        if not isinstance(hold, (int, float)) or not 0 < hold <= 10:
            raise Bad("hold_s must be in (0, 10] s")
        if pin == 4:
            self.calibrate_until = self.t + hold + 1.5
        return {"ok": True}

    def impulse(self, body):
        kind = body.get("kind") if isinstance(body, dict) else None
        if kind == "shake":
            self.shake_until = self.t + 0.8
        elif kind == "tap":
            self.tap_until = self.t + 0.1
        else:
            raise Bad("unknown impulse %r (shake or tap)" % (kind,))
        return {"ok": True}

    def record(self, body):
        action = body.get("action") if isinstance(body, dict) else None
        if action == "start":
            if self.recording_since is not None:
                raise Bad("already recording")
            self.recording_since = self.t
            return {"recording": True}
        if action == "stop":
            if self.recording_since is None:
                raise Bad("not recording")
            duration = self.t - self.recording_since
            self.recording_since = None
            return {"duration_s": round(duration, 3)}
        raise Bad('action must be "start" or "stop"')


def make_frames(directory):
    """FRAME_IMAGES distinct 640x480 JPEGs (ffmpeg's test pattern, its hue turning), as bytes."""
    subprocess.run(["ffmpeg", "-loglevel", "error", "-f", "lavfi", "-i", "testsrc2=s=640x480:r=25,hue=h=t*90",
                    "-frames:v", str(FRAME_IMAGES), "-q:v", "6", os.path.join(directory, "f%03d.jpg")], check=True)
    frames = []
    for k in range(1, FRAME_IMAGES + 1):
        with open(os.path.join(directory, "f%03d.jpg" % k), "rb") as f:
            frames.append(f.read())
    return frames


def run_clock(sim, slow, stop):
    """Steps the simulation at 200 Hz of wall time; simulated time runs at `slow` x real time."""
    last = time.monotonic()
    while not stop.is_set():
        time.sleep(0.005)
        now = time.monotonic()
        with sim.lock:
            sim.step((now - last) * slow)
            sim.factor_window.append((now, sim.t))
            while sim.factor_window and now - sim.factor_window[0][0] > 1.0:
                sim.factor_window.popleft()
        last = now


def realtime_factor(sim):
    w = sim.factor_window
    if len(w) < 2 or w[-1][0] - w[0][0] < 0.2:
        return 1.0
    return (w[-1][1] - w[0][1]) / (w[-1][0] - w[0][0])


class Handler(BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"
    server_version = "imubench-live-mock"
    sim = None
    run_root = None

    def setup(self):
        super().setup()
        # Headers and body are two writes: without TCP_NODELAY, Nagle's algorithm holds the body until the browser's
        # delayed ACK of the headers (40 ms on Linux, on a kept-alive connection): every frame would take 40 ms more.
        self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def log_message(self, fmt, *a):  # quiet: only errors go to stderr
        pass

    def reply(self, code, body, ctype, extra=None):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def json(self, code, obj):
        self.reply(code, json.dumps(obj, ensure_ascii=False).encode(), "application/json; charset=utf-8")

    def authorised(self, query):
        token = self.sim.args.token
        if token is None or query.get("token", [""])[0] == token:
            return True
        self.json(403, {"error": "this server needs the token of the URL it printed (?token=...)"})
        return False

    def do_GET(self):
        url = urlparse(self.path)
        query = parse_qs(url.query)
        if not self.authorised(query):
            return
        files = {"/": (WEB, "index.html", "text/html; charset=utf-8"), "/live.js": (WEB, "live.js", "text/javascript; charset=utf-8"),
                 "/live.css": (WEB, "live.css", "text/css; charset=utf-8"),
                 "/dygraph.min.js": (DYGRAPHS, "dygraph.min.js", "text/javascript; charset=utf-8"),
                 "/dygraph.min.css": (DYGRAPHS, "dygraph.min.css", "text/css; charset=utf-8")}
        sim = self.sim
        if url.path in files:
            d, name, ctype = files[url.path]
            with open(os.path.join(d, name), "rb") as f:
                self.reply(200, f.read(), ctype)
        elif url.path == "/api/info":
            with sim.lock:
                self.json(200, sim.info())
        elif url.path == "/api/state":
            with sim.lock:
                self.json(200, sim.state(realtime_factor(sim)))
        elif url.path == "/api/frame.jpg":
            with sim.lock:
                body, n, t = sim.frames[sim.frame_image], sim.frame_n, sim.frame_t
            self.reply(200, body, "image/jpeg", {"X-Frame": str(n), "X-Sim-Time": "%.4f" % t})
        elif url.path == "/api/stream":
            self.stream()
        else:
            self.json(404, {"error": "no such resource: " + url.path})

    def stream(self):
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        try:
            while True:
                with self.sim.lock:
                    data = json.dumps(self.sim.state(realtime_factor(self.sim)), ensure_ascii=False)
                self.wfile.write(("data: " + data + "\n\n").encode())
                self.wfile.flush()
                time.sleep(0.04)
        except (BrokenPipeError, ConnectionResetError):
            pass

    def do_POST(self):
        url = urlparse(self.path)
        if not self.authorised(parse_qs(url.query)):
            return
        actions = {"/api/target": Sim.set_targets, "/api/press": Sim.press, "/api/impulse": Sim.impulse, "/api/record": Sim.record}
        if url.path not in actions:
            self.json(404, {"error": "no such resource: " + url.path})
            return
        try:
            length = int(self.headers.get("Content-Length") or 0)
            if length > MAX_BODY:
                self.close_connection = True
                raise Bad("request body over %d bytes" % MAX_BODY)
            raw = self.rfile.read(length)
            try:
                body = json.loads(raw.decode("utf-8"))
            except (UnicodeDecodeError, ValueError) as e:
                raise Bad("malformed JSON: %s" % e)
            with self.sim.lock:
                result = actions[url.path](self.sim, body)
            if url.path == "/api/record" and body.get("action") == "stop":
                result = self.write_run(result)
            self.json(200, result)
        except Bad as e:
            self.json(400, {"error": str(e)})

    def write_run(self, result):
        """What the real server's stop does, in miniature: a run directory and a scenario file (after a pause)."""
        time.sleep(2.0)  # the real one re-runs the recorded scenario
        stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
        run_dir = os.path.join(self.run_root, "live-" + stamp)
        os.makedirs(run_dir, exist_ok=True)
        scenario = os.path.join(run_dir, "recorded.yaml")
        with open(scenario, "w") as f:
            f.write("# recorded by live_mock_server.py (no motion: a mock)\nname: live_%s\nduration_s: %.3f\n" % (stamp, result["duration_s"]))
        return {"run_dir": run_dir, "scenario": scenario, "duration_s": result["duration_s"], "replay_max_dev_deg": 0.0}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", nargs="?")
    p.add_argument("--sketch")
    p.add_argument("--port", type=int, default=8765)
    p.add_argument("--no-browser", action="store_true")
    p.add_argument("--lang", choices=["en", "fr"], default="en")
    p.add_argument("--listen")
    p.add_argument("--setup", choices=list(SETUPS))
    p.add_argument("--slow", type=float, default=1.0)
    p.add_argument("--token")
    args = p.parse_args()
    if args.setup is None:
        name = os.path.basename(args.scenario or "")
        args.setup = next((s for s in ("table", "motor_bench", "wedge") if s.split("_")[0] in name), "rig")
    if args.listen not in (None, "127.0.0.1", "localhost", "::1") and args.token is None:  # as the real one: another
        args.token = secrets.token_hex(16)                                                  # address needs a token
    def interrupted(*_):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, interrupted)  # a kill cleans up like Ctrl-C
    tmp = tempfile.mkdtemp(prefix="live_mock_")
    try:
        Handler.sim = sim = Sim(args, make_frames(tmp))
        Handler.run_root = os.path.join(tmp, "runs")
        server = ThreadingHTTPServer((args.listen or "127.0.0.1", args.port), Handler)
        server.daemon_threads = True
        stop = threading.Event()
        threading.Thread(target=run_clock, args=(sim, args.slow, stop), daemon=True).start()
        port = server.server_address[1]
        print("imubench live (mock): http://%s:%d/%s" % (args.listen or "127.0.0.1", port,
                                                         "?token=" + args.token if args.token else ""), flush=True)
        try:
            server.serve_forever()
        except KeyboardInterrupt:
            pass
        finally:
            stop.set()
            server.server_close()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
