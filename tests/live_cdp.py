#!/usr/bin/python3
"""The live page in headless Chromium, driven through the Chrome DevTools Protocol with real input events.

    live_cdp.py --chrome PATH --url URL --out DIR [--mode main|token] [--lang fr|en]

Starts Chromium (--remote-debugging-port=0, its port read from DIR/profile/DevToolsActivePort), opens URL#selftest,
and checks the page as a student would use it. `main`: the labels in the server's language; a drag of slider-roll's
thumb (mouse pressed on the thumb, moved to 45 degrees, released) turns the true roll in the HUD by more than 10 degrees
and changes the view's pixels; three more drags (slider-pitch) for the latency figures; ArrowRight on the view raises the
yaw target; the page's self-test (input-to-state and input-to-screen latency, measured by the page on its own events)
passes; no console error, no exception, no failed request; a 1366x900 screenshot DIR/live.png. `token` (a server
started with --listen: every URL needs the token): the page streams, shows frames and the English labels, with no
failed request. Each check prints "ok   NAME" or "FAIL NAME"; exit 1 on any failure. Python's standard library and
python3-websocket (Debian).
"""

import argparse
import base64
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.parse
import urllib.request

import websocket


class Cdp:
    """One page target: commands (with their replies) and the events received meanwhile."""

    def __init__(self, ws_url):
        self.ws = websocket.create_connection(ws_url, timeout=30, suppress_origin=True)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        mid = self.next_id
        self.ws.send(json.dumps({"id": mid, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == mid:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"].get("message")))
                return m.get("result", {})
            if "method" in m:
                self.events.append(m)

    def eval(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError("evaluate %r: %s" % (expression[:60], r["exceptionDetails"].get("text")))
        return r["result"].get("value")

    def pump(self, seconds):
        """Let the page run for `seconds`, collecting its events."""
        end = time.monotonic() + seconds
        self.ws.settimeout(0.05)
        try:
            while time.monotonic() < end:
                try:
                    m = json.loads(self.ws.recv())
                except websocket.WebSocketTimeoutException:
                    continue
                if "method" in m:
                    self.events.append(m)
        finally:
            self.ws.settimeout(30)

    def wait_for(self, expression, seconds, step=0.1):
        """Polls `expression` until it is truthy; its last value."""
        end = time.monotonic() + seconds
        while True:
            v = self.eval(expression)
            if v or time.monotonic() > end:
                return v
            self.pump(step)

    def mouse(self, kind, x, y, buttons=0, button="none", clicks=0):
        self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button=button, buttons=buttons, clickCount=clicks)

    def drag(self, x0, y0, x1, y1, steps=12, pause=0.02):
        """A real mouse drag: pressed at (x0, y0), moved in `steps`, released at (x1, y1)."""
        self.mouse("mouseMoved", x0, y0)
        self.mouse("mousePressed", x0, y0, buttons=1, button="left", clicks=1)
        for k in range(1, steps + 1):
            self.pump(pause)
            self.mouse("mouseMoved", x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps, buttons=1, button="left")
        self.mouse("mouseReleased", x1, y1, button="left", clicks=1)

    def key(self, key, code, vk):
        for kind in ("rawKeyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key=key, code=code, windowsVirtualKeyCode=vk,
                      nativeVirtualKeyCode=vk)

    def problems(self):
        """Console errors, exceptions and failed loads seen so far, as text."""
        out = []
        for e in self.events:
            p = e.get("params", {})
            if e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))))
            elif e["method"] == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("exception: %s %s" % (d.get("text", ""), d.get("exception", {}).get("description", "")))
            elif e["method"] == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: %s %s" % (p["entry"].get("text", ""), p["entry"].get("url", "")))
        return out


class Checks:
    def __init__(self):
        self.failed = 0

    def __call__(self, name, ok, detail=""):
        print(("ok   " if ok else "FAIL ") + name + ("" if ok or not detail else "  (%s)" % detail), flush=True)
        if not ok:
            self.failed += 1
        return ok


def start_chrome(chrome, profile):
    shutil.rmtree(profile, ignore_errors=True)
    os.makedirs(profile)
    proc = subprocess.Popen([chrome, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--mute-audio",
                             "--hide-scrollbars", "--remote-debugging-port=0", "--user-data-dir=" + profile,
                             "--window-size=1366,900", "about:blank"],
                            stdout=subprocess.DEVNULL, stderr=open(profile + ".log", "w"), start_new_session=True)
    port_file = os.path.join(profile, "DevToolsActivePort")
    end = time.monotonic() + 20
    while time.monotonic() < end:
        if proc.poll() is not None:
            raise RuntimeError("Chromium exited (%d): see %s.log" % (proc.returncode, profile))
        try:
            with open(port_file) as f:
                port = int(f.readline())
            break
        except (OSError, ValueError):
            time.sleep(0.05)
    else:
        raise RuntimeError("no %s after 20 s" % port_file)
    end = time.monotonic() + 10
    while True:
        try:
            targets = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port, timeout=5))
            pages = [t for t in targets if t.get("type") == "page"]
            if pages:
                return proc, pages[0]["webSocketDebuggerUrl"]
        except OSError:
            pass
        if time.monotonic() > end:
            raise RuntimeError("no page target in Chromium")
        time.sleep(0.1)


def stop_chrome(proc):
    """Chromium and every process it started (its own session: the renderers too, which outlive a killed browser)."""
    for sig, wait in ((signal.SIGTERM, 5), (signal.SIGKILL, 5)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(wait)
        except subprocess.TimeoutExpired:
            continue
        try:  # the browser is gone; its children get the same signal
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        break


def api(url, path):
    """GET path on the server of `url` (with its token, if any) as JSON."""
    u = urllib.parse.urlsplit(url)
    token = urllib.parse.parse_qs(u.query).get("token", [None])[0]
    q = "?token=" + token if token else ""
    return json.load(urllib.request.urlopen("%s://%s/%s%s" % (u.scheme, u.netloc, path, q), timeout=5))


# Helpers evaluated in the page.
VIEW_HASH = """(function(){var i=document.getElementById('view');if(!i.naturalWidth)return null;
var c=document.createElement('canvas');c.width=i.naturalWidth;c.height=i.naturalHeight;var x=c.getContext('2d');
x.drawImage(i,0,0);var d=x.getImageData(0,0,c.width,c.height).data,h=2166136261;
for(var k=0;k<d.length;k+=7){h^=d[k];h=Math.imul(h,16777619)>>>0;}return h+':'+(i.dataset.frame||'');})()"""
HUD_NUM = "(function(){var t=document.getElementById('hud-truth-%s').textContent;return t==='—'?null:parseFloat(t.replace(',','.'));})()"
RECT = "(function(){var r=document.getElementById('%s').getBoundingClientRect();return [r.left,r.top,r.width,r.height];})()"


def wait_for_rest(cdp, url, joint, seconds):
    """Until the joint is at its target (the next drag then measures from rest)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        st = api(url, "api/state")
        if abs(st["joints"][joint] - st["targets"][joint]) < 0.2:
            return True
        cdp.pump(0.1)
    return False


def thumb(cdp, slider_id, value=None):
    """The centre of a range input's thumb at its value or at `value` (Chromium's thumb is about 16 px wide)."""
    left, top, width, height = cdp.eval(RECT % slider_id)
    lo, hi, v = cdp.eval("(function(){var s=document.getElementById('%s');return [+s.min,+s.max,+s.value];})()" % slider_id)
    if value is not None:
        v = min(hi, max(lo, value))
    frac = (v - lo) / (hi - lo) if hi > lo else 0.5
    return left + 8 + frac * (width - 16), top + height / 2


def main_checks(cdp, args, check):
    fr = args.lang == "fr"
    check("the page streams the state", cdp.wait_for("window.liveSelftest && window.liveSelftest.streaming", 20))
    check("a first frame is shown", cdp.wait_for("+(document.getElementById('view').dataset.frame||-1) >= 0", 10))
    check("the truth is in the HUD", cdp.wait_for(HUD_NUM % "roll" + " !== null", 5))
    words = cdp.eval("document.body.innerText")
    want = (["laboratoire en direct", "ROULIS", "TANGAGE", "LACET", "vérité", "accéléromètre", "consigne", "Secouer",
             "Tapoter", "Enregistrer", "Clavier\u00a0:"] if fr else
            ["live lab", "roll", "pitch", "yaw", "truth", "accelerometer", "target", "Shake", "Tap", "Record", "Keyboard:"])
    missing = [w for w in want if w not in words]
    check("the labels in %s" % ("French" if fr else "English"), not missing, "missing: %s" % missing)
    check("html lang=%s" % args.lang, cdp.eval("document.documentElement.lang") == args.lang)
    info = api(args.url, "api/info")
    if info.get("sketch"):
        check("the serial monitor shows the sketch's lines", cdp.wait_for("document.getElementById('serial').textContent.length > 0", 10))
        check("the LCD is shown", cdp.wait_for("!document.getElementById('lcd-box').hidden", 10))
    roll0 = cdp.eval(HUD_NUM % "roll")
    hash0 = cdp.wait_for(VIEW_HASH, 3)
    # The drag of slider-roll's thumb to 45° (-45° from a positive roll): within ±90°, where the course's roll (the
    # HUD's) is the roll joint's angle.
    x, y = thumb(cdp, "slider-roll")
    x1, _ = thumb(cdp, "slider-roll", 45 if cdp.eval("+document.getElementById('slider-roll').value") <= 0 else -45)
    cdp.drag(x, y, x1, y)
    sample = cdp.wait_for("window.liveSelftest && window.liveSelftest.samples >= 1 && window.liveSelftest", 6)
    check("the page measured the slider's input-to-screen latency", bool(sample), json.dumps(cdp.eval("window.liveSelftest")))
    target_roll = api(args.url, "api/state")["targets"].get("roll")
    check("the drag set a roll target over 10 degrees away", isinstance(target_roll, (int, float)) and isinstance(roll0, (int, float))
          and abs(target_roll - roll0) > 10, "target %r" % target_roll)
    moved = cdp.wait_for("Math.abs(%s - %r) > 10" % (HUD_NUM % "roll", roll0), 8)
    roll1 = cdp.eval(HUD_NUM % "roll")
    check("the HUD's true roll changed by more than 10 degrees", bool(moved), "%r -> %r" % (roll0, roll1))
    print("    true roll in the HUD: %r -> %r (target %r)" % (roll0, roll1, target_roll), flush=True)
    cdp.pump(0.3)
    hash1 = cdp.wait_for(VIEW_HASH, 3)
    check("the view's image changed (pixels and frame number)", hash0 and hash1 and hash0.split(":")[0] != hash1.split(":")[0]
          and hash0.split(":")[1] != hash1.split(":")[1], "%s -> %s" % (hash0, hash1))
    # Three more drags (slider-pitch, 20° right, left, right): more latency samples.
    for k in range(3):
        n = cdp.eval("window.liveSelftest.samples")
        x, y = thumb(cdp, "slider-pitch")
        x1, _ = thumb(cdp, "slider-pitch", cdp.eval("+document.getElementById('slider-pitch').value") + (20 if k % 2 == 0 else -20))
        cdp.drag(x, y, x1, y, steps=6)
        cdp.wait_for("window.liveSelftest.samples + window.liveSelftest.timeouts > %d" % n, 6)
        wait_for_rest(cdp, args.url, "pitch", 5)
    # A key: ArrowRight on the view raises the yaw target.
    yaw0 = api(args.url, "api/state")["targets"].get("yaw")
    vx, vy, vw, vh = cdp.eval(RECT % "view-box")
    cdp.mouse("mousePressed", vx + vw / 2, vy + vh / 2, buttons=1, button="left", clicks=1)
    cdp.mouse("mouseReleased", vx + vw / 2, vy + vh / 2, button="left", clicks=1)
    cdp.key("ArrowRight", "ArrowRight", 39)
    end = time.monotonic() + 3
    yaw1 = yaw0
    while time.monotonic() < end and yaw1 == yaw0:
        cdp.pump(0.1)
        yaw1 = api(args.url, "api/state")["targets"].get("yaw")
    check("ArrowRight raises the yaw target", isinstance(yaw1, (int, float)) and yaw1 > yaw0, "%r -> %r" % (yaw0, yaw1))
    check("the yaw slider follows", cdp.wait_for("+document.getElementById('slider-yaw').value > %r" % yaw0, 2))
    cdp.pump(1.5)
    r = cdp.eval("window.liveSelftest")
    print("    self-test: " + json.dumps(r), flush=True)
    check("the page's self-test passed", bool(r and r.get("ok")), json.dumps(r))
    if r:
        print("    latency: input -> state %s ms, input -> screen %s ms (first drag); over %d inputs from rest: median %s ms, worst %s ms"
              % (r.get("state_latency_ms"), r.get("screen_latency_ms"), r.get("samples", 0),
                 r.get("screen_latency_ms_median"), r.get("screen_latency_ms_max")), flush=True)
        print("    of which (medians): the POST answered %s ms after the input; the frame rendered at the moved state's time "
              "or later shown %s ms after that state (the first frame of any time after it: %s ms after the input)"
              % (r.get("post_ms_median"), r.get("frame_after_state_ms_median"), r.get("first_frame_after_state_ms_median")),
              flush=True)
        print("    page: %s states/s, %s frames/s (%s ms from a frame's request to its load on average), a redraw %s ms on "
              "average (the plots %s ms), %s ms at worst" % (r.get("states_per_s"), r.get("frames_per_s"), r.get("frame_fetch_ms_mean"),
                                                            r.get("render_ms_mean"), r.get("plots_ms_mean"), r.get("render_ms_max")), flush=True)
        with open(os.path.join(args.out, "latency.json"), "w") as f:
            json.dump(r, f, indent=1)
    # The screenshot as a student sees the page: without the self-test's figures, nothing focused.
    cdp.eval("document.getElementById('selftest').style.display = 'none'; document.activeElement.blur(); true")
    cdp.pump(0.2)
    shot = cdp.call("Page.captureScreenshot", format="png", clip={"x": 0, "y": 0, "width": 1366, "height": 900, "scale": 1})
    png = base64.b64decode(shot["data"])
    with open(os.path.join(args.out, "live.png"), "wb") as f:
        f.write(png)
    check("screenshot kept: %s" % os.path.join(args.out, "live.png"), len(png) > 20000)


def token_checks(cdp, args, check):
    check("with the token: the page streams the state", cdp.wait_for("window.liveSelftest && window.liveSelftest.streaming", 20))
    check("with the token: a frame is shown", cdp.wait_for("+(document.getElementById('view').dataset.frame||-1) >= 0", 10))
    words = cdp.eval("document.body.innerText")
    want = ["live lab", "truth", "accelerometer", "target", "Shake", "Record"] if args.lang == "en" else ["vérité", "consigne"]
    check("the labels in %s" % ("English" if args.lang == "en" else "French"), all(w in words for w in want),
          "missing: %s" % [w for w in want if w not in words])
    info = api(args.url, "api/info")
    if not info.get("sketch"):
        check("no sketch: no LCD, no serial monitor, a note", cdp.eval(
            "document.getElementById('lcd-box').hidden && document.getElementById('serial-box').hidden && "
            "!document.getElementById('no-sketch').hidden"))
    cdp.pump(1.0)
    r = cdp.eval("window.liveSelftest")
    check("the page's strings: every key in both languages, no script error",
          bool(r) and not r["missing_strings"] and not r["errors"], json.dumps(r))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--chrome", required=True)
    p.add_argument("--url", required=True, help="the page's address as the server printed it (with ?token=... if any)")
    p.add_argument("--out", required=True)
    p.add_argument("--mode", choices=["main", "token"], default="main")
    p.add_argument("--lang", choices=["fr", "en"], default="fr")
    args = p.parse_args()

    def terminated(*_):  # timeout(1)'s SIGTERM: Chromium is still stopped (the finally below)
        raise SystemExit(1)

    signal.signal(signal.SIGTERM, terminated)
    check = Checks()
    profile = os.path.join(args.out, "profile" if args.mode == "main" else "profile-token")
    proc = None
    try:
        proc, ws_url = start_chrome(args.chrome, profile)
        cdp = Cdp(ws_url)
        for domain in ("Runtime", "Log", "Page"):
            cdp.call(domain + ".enable")
        cdp.call("Emulation.setDeviceMetricsOverride", width=1366, height=900, deviceScaleFactor=1, mobile=False)
        base = args.url.split("#")[0]
        cdp.call("Page.navigate", url=base + "#selftest")
        (main_checks if args.mode == "main" else token_checks)(cdp, args, check)
        problems = cdp.problems()
        check("no console error, exception or failed request", not problems, "; ".join(problems[:5]))
    except (RuntimeError, OSError, websocket.WebSocketException, KeyError, TypeError, ValueError) as e:
        check("the browser session", False, "%s: %s" % (type(e).__name__, e))
    finally:
        if proc:
            stop_chrome(proc)
        shutil.rmtree(profile, ignore_errors=True)
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
