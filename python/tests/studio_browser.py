"""A real headless Chromium for the Studio web tests, driven over the Chrome DevTools Protocol
with the websockets client Studio itself depends on (no WebDriver in between)."""
import base64
import contextlib
import itertools
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request

from websockets.sync.client import connect

# what a root, GPU-less, offline machine needs: no sandbox (root), WebGL in software
# (SwiftShader through ANGLE), and nothing that would reach for the network on its own
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--mute-audio",
         "--force-device-scale-factor=1", "--window-size=1280,900")

# keeps a copy of every text the page puts on the clipboard (ImGui's SetClipboardText
# reaches the browser as navigator.clipboard.writeText), then lets the browser go on
RECORD_CLIPBOARD = """
window.__copies = [];
if (navigator.clipboard) {
  const write = navigator.clipboard.writeText.bind(navigator.clipboard);
  navigator.clipboard.writeText = (text) => { window.__copies.push(text);
                                              return write(text).catch(() => {}); };
}
"""


def find_chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


class Chromium:
    def __init__(self, timeout=30):
        self.profile = tempfile.mkdtemp(prefix="glider_chromium_")
        self.proc = subprocess.Popen(
            [find_chromium(), *FLAGS, f"--user-data-dir={self.profile}",
             "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self._ids = itertools.count(1)
        self._exit = contextlib.ExitStack()
        self.ws = self._exit.enter_context(connect(self._page_socket(timeout), max_size=None,
                                                   open_timeout=timeout))
        self.console = []

    def _page_socket(self, timeout):
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                raise RuntimeError(f"chromium exited: {self.proc.stderr.read()[-2000:]}")
            if os.path.exists(port_file) and open(port_file).read().count("\n") >= 1:
                port = int(open(port_file).read().split()[0])
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list") as r:
                    pages = [t for t in json.load(r) if t["type"] == "page"]
                if pages:
                    return pages[0]["webSocketDebuggerUrl"]
            time.sleep(0.1)
        raise TimeoutError("chromium did not open its DevTools port")

    def cdp(self, method, timeout=30, **params):
        """One DevTools command; events that arrive meanwhile are kept in self.console."""
        mid = next(self._ids)
        self.ws.send(json.dumps({"id": mid, "method": method, "params": params}))
        end = time.monotonic() + timeout
        while True:
            msg = json.loads(self.ws.recv(timeout=max(0.1, end - time.monotonic())))
            if msg.get("id") == mid:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            if msg.get("method") == "Runtime.consoleAPICalled":
                self.console.append(" ".join(str(a.get("value", a.get("description", "")))
                                             for a in msg["params"]["args"]))

    def open(self, url):
        self.cdp("Runtime.enable")
        self.cdp("Page.enable")
        self.cdp("Page.addScriptToEvaluateOnNewDocument", source=RECORD_CLIPBOARD)
        self.cdp("Page.navigate", url=url)

    def evaluate(self, expression):
        r = self.cdp("Runtime.evaluate", expression=expression, returnByValue=True,
                     awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def click(self, x, y):
        """A left click at page pixels (x, y), as a mouse would give it."""
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.cdp("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                     buttons=0 if kind == "mouseMoved" else 1, clickCount=1)
            time.sleep(0.05)  # a frame or more apart, as a hand would be

    def screenshot(self):
        """The page as PNG bytes (encoded for speed: SwiftShader frames are slow enough)."""
        return base64.b64decode(self.cdp("Page.captureScreenshot", format="png",
                                         optimizeForSpeed=True)["data"])

    def close(self):
        try:
            self._exit.close()
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
            shutil.rmtree(self.profile, ignore_errors=True)
