#!/usr/bin/env python3
"""The live page in a real browser: Debian's chromium, headless, driven through its DevTools
protocol. It loads the page from `hashire live`, types 走れ, 045右折, 跳躍 and 停止 into the box as
a person would (text inserted, then Enter), and checks after each that the status line shows the
runner doing it and that the picture changes; a refused input shows its error inline. Screenshots
go to OUT (one is docs/images/live.png).

    browser_test.py HASHIRE OUT        (exit 77: no chromium or no python3-websocket, so skipped)
"""
import base64, json, os, shutil, socket, subprocess, sys, tempfile, time, urllib.request

try:
    import websocket  # python3-websocket
except ImportError:
    print("skipped: python3-websocket is not installed"); sys.exit(77)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if not CHROMIUM:
    print("skipped: chromium is not installed"); sys.exit(77)

def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]

def fail(message):
    print("FAIL:", message); sys.exit(1)

class Browser:
    def __init__(self, profile):
        self.port = free_port()
        self.process = subprocess.Popen([CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                         f"--remote-debugging-port={self.port}", f"--user-data-dir={profile}",
                                         "--window-size=900,700", "about:blank"],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(200):
            try:
                pages = json.load(urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json/list", timeout=1))
                page = next(p for p in pages if p["type"] == "page")
                self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=20)
                break
            except Exception:
                time.sleep(0.1)
        else:
            fail("chromium did not start its DevTools endpoint")
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    fail(f"{method}: {message['error']}")
                return message.get("result", {})

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        return result.get("result", {}).get("value")

    def type_and_enter(self, text):
        self.evaluate("document.getElementById('command').focus()")
        self.call("Input.insertText", text=text)
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key="Enter", code="Enter", windowsVirtualKeyCode=13, nativeVirtualKeyCode=13,
                      text="\r" if kind == "keyDown" else "")

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
        return data

    def close(self):
        self.process.terminate()
        self.process.wait(timeout=10)

def wait_for(browser, expression, what, seconds=10.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = browser.evaluate(expression)
        if value:
            return value
        time.sleep(0.1)
    status = browser.evaluate("document.getElementById('status').textContent")
    fail(f"{what} (status line: {status!r})")

def post_control(port, body):
    request = urllib.request.Request(f"http://127.0.0.1:{port}/control", data=json.dumps(body).encode(), method="POST",
                                     headers={"Content-Type": "application/json"})
    reply = json.load(urllib.request.urlopen(request, timeout=5))
    if not reply.get("ok"):
        fail(f"/control {body} answered {reply}")

def main():
    hashire, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    port = free_port()
    record = os.path.join(out, "session.txt")
    server = subprocess.Popen([hashire, "live", "--port", str(port), "--record", record], stdout=subprocess.PIPE, text=True)
    if "open http://127.0.0.1" not in server.stdout.readline():
        fail("hashire live did not say where it listens")
    profile = tempfile.mkdtemp(prefix="hashire-chromium-")
    browser = Browser(profile)
    try:
        browser.call("Page.enable")
        browser.call("Page.navigate", url=f"http://127.0.0.1:{port}/")
        wait_for(browser, "document.getElementById('status').dataset.state === 'standing'", "the page shows a standing runner")
        wait_for(browser, "document.getElementById('view').naturalWidth === 640", "the view shows frames")
        before = browser.screenshot(os.path.join(out, "0-standing.png"))
        steps = [("走れ", "running", "走れ"), ("045右折", "turning", "045右折"), ("跳躍", "jumping", "跳躍"), ("停止", "stopping", "停止")]
        for i, (text, state, canonical) in enumerate(steps, start=1):
            if text == "跳躍":  # a turn must end before a leap is seen as one: wait until it runs straight
                wait_for(browser, "document.getElementById('status').dataset.state === 'running'", "the turn ends")
            browser.type_and_enter(text)
            wait_for(browser, f"document.getElementById('status').dataset.commands === '{i}'", f"{text}: the session counts it")
            wait_for(browser, f"document.getElementById('status').dataset.state === '{state}'", f"{text}: the status says {state}")
            wait_for(browser, f"document.getElementById('history').textContent.includes('{canonical}')", f"{text}: the history lists it")
            if browser.evaluate("document.getElementById('command').value") != "":
                fail(f"{text}: the box was not cleared")
            shot = browser.screenshot(os.path.join(out, f"{i}-{state}.png"))
            if shot == before:
                fail(f"{text}: the picture did not change")
            before = shot
        wait_for(browser, "document.getElementById('status').dataset.state === 'standing'", "the runner comes to rest")
        # Refused input: an inline error with the parser's suggestions, and nothing entered.
        browser.type_and_enter("fly")
        error = wait_for(browser, "document.getElementById('error').textContent.includes('fly') && document.getElementById('error').textContent",
                         "an error for 'fly'")
        if "unknown command 'fly'" not in error or "did you mean" not in error:
            fail(f"the error for 'fly' was {error!r}")
        if browser.evaluate("document.getElementById('status').dataset.commands") != "4":
            fail("a refused command was entered")
        browser.screenshot(os.path.join(out, "5-error.png"))
        # Another client slows the session down: this page's menu follows, a value it lacks included.
        for value in ("0.5", "0.05"):
            post_control(port, {"action": "speed", "factor": float(value)})
            wait_for(browser, f"document.getElementById('factor').value === '{value}'", f"the speed menu shows {value}")
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
        server.send_signal(2)  # Ctrl-C: stops cleanly and keeps the recording
        code = server.wait(timeout=20)
    if code != 0:
        fail(f"hashire live exited {code} on Ctrl-C")
    with open(record, encoding="utf-8") as f:
        recording = f.read()
    for _, _, canonical in steps:
        if f" {canonical}\n" not in recording:
            fail(f"the recording lacks {canonical}:\n{recording}")
    plan = subprocess.run([hashire, "plan", record], capture_output=True, text=True)
    if plan.returncode != 0:
        fail(f"the recording is not a script hashire reads: {plan.stderr}")
    print("PASS: the page typed 走れ, 045右折, 跳躍, 停止; status, history and picture followed; the recording has them")

if __name__ == "__main__":
    main()
