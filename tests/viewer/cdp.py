"""A minimal Chrome DevTools Protocol client over --remote-debugging-pipe (Python stdlib only).

Chromium reads CDP messages from fd 3 and writes them to fd 4, each a JSON object terminated by
a NUL byte. Browser.* commands go to the browser; page commands to a target session attached
with Target.attachToTarget(flatten=True).
"""

import base64
import json
import os
import select
import shutil
import subprocess
import tempfile
import time


def find_chromium():
    """ERLANGEN_CHROMIUM (a path, or "none" to skip the browser tests), else chromium on PATH."""
    chosen = os.environ.get("ERLANGEN_CHROMIUM")
    if chosen:
        return None if chosen == "none" else chosen
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    def __init__(self, width=1400, height=900, timeout=30):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="erlangen-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        self._log = open(os.path.join(self.profile, "chromium.log"), "wb")
        exe = find_chromium()
        if not exe:
            raise RuntimeError("chromium not found")
        args = [
            exe, "--headless=new", "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu-sandbox",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--enable-webgl",
            "--ignore-gpu-blocklist", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
            "--allow-file-access-from-files", "--hide-scrollbars", "--force-device-scale-factor=1",
            f"--window-size={width},{height}", f"--user-data-dir={self.profile}", "about:blank",
        ]

        def child_fds():  # runs in the child before exec; close_fds would close 3 and 4 after it
            r, w = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(r, 3)
            os.dup2(w, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        self.process = subprocess.Popen(args, preexec_fn=child_fds, pass_fds=(), stdin=subprocess.DEVNULL,
                                        stdout=subprocess.DEVNULL, stderr=self._log, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        self.page("Page.enable")
        self.page("Runtime.enable")
        self.page("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)

    def _send(self, message):
        data = json.dumps(message).encode() + b"\0"
        while data:
            n = os.write(self._to_browser, data)
            data = data[n:]

    def _receive(self, deadline):
        while b"\0" not in self._buffer:
            remaining = deadline - time.time()
            if remaining <= 0:
                raise TimeoutError("no answer from chromium")
            ready, _, _ = select.select([self._from_browser], [], [], remaining)
            if ready:
                chunk = os.read(self._from_browser, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, session=None, **params):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        self._send(message)
        deadline = time.time() + self.timeout
        while True:
            answer = self._receive(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def page(self, method, **params):
        return self.call(method, session=self.session, **params)

    def evaluate(self, expression):
        result = self.page("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def open(self, url, ready="window.erlangenViewer && window.erlangenViewer.ready"):
        self.page("Page.navigate", url=url)
        deadline = time.time() + self.timeout
        while time.time() < deadline:
            try:
                if self.evaluate(f"!!({ready})"):
                    return
            except RuntimeError:
                pass
            time.sleep(0.1)
        raise TimeoutError(f"{url} did not become ready")

    def mouse(self, kind, x, y, button="left", buttons=None, modifiers=0, click_count=1):
        if buttons is None:
            buttons = 1 if kind in ("mousePressed", "mouseMoved") and button == "left" else 0
        self.page("Input.dispatchMouseEvent", type=kind, x=x, y=y, button=button, buttons=buttons,
                  clickCount=click_count, modifiers=modifiers)

    def move(self, x, y):
        self.page("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y, button="none", buttons=0)

    def click(self, x, y):
        self.mouse("mousePressed", x, y)
        self.mouse("mouseReleased", x, y, buttons=0)

    def drag(self, start, end, steps=10):
        self.mouse("mousePressed", *start)
        for k in range(1, steps + 1):
            t = k / steps
            self.mouse("mouseMoved", start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1]))
        self.mouse("mouseReleased", *end, buttons=0)

    def screenshot(self, path):
        """Writes a PNG of the viewport to `path`; returns a Screenshot to sample."""
        data = self.page("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
        return Screenshot(self, data)

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self._to_browser)
        os.close(self._from_browser)
        shutil.rmtree(self.profile, ignore_errors=True)


class Screenshot:
    """A captured PNG, decoded by the browser itself (an <img> drawn into a canvas) when sampled:
    the pixels are the screenshot's, not the page's canvases'."""

    def __init__(self, browser, data):
        self.browser, self.data = browser, data

    def _run(self, body):
        return self.browser.evaluate(
            "(async () => { const img = new Image(); img.src = 'data:image/png;base64," + self.data + "';"
            " await img.decode(); const c = document.createElement('canvas'); c.width = img.width;"
            " c.height = img.height; const g = c.getContext('2d'); g.drawImage(img, 0, 0);"
            " const px = (x, y) => Array.from(g.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3));"
            + body + " })()")

    def pixels(self, points):
        """RGB triples at the (x, y) points (CSS pixels = screenshot pixels at scale 1)."""
        return self._run("return %s.map(([x, y]) => px(x, y));" % json.dumps([list(p) for p in points]))

    def region(self, x, y, w, h):
        """Distinct colours and the fraction of non-white pixels in a rectangle."""
        return self._run(
            "const d = g.getImageData(%d, %d, %d, %d).data; const seen = new Set(); let ink = 0;"
            " for (let i = 0; i < d.length; i += 4) { seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);"
            " if (d[i] + d[i + 1] + d[i + 2] < 720) ++ink; }"
            " return { colours: seen.size, ink: ink / (d.length / 4) };" % (x, y, w, h))

    def difference(self, other, x, y, w, h):
        """The fraction of pixels of the rectangle that differ (by > 30 in a channel) from `other`'s."""
        return self._run(
            "const img2 = new Image(); img2.src = 'data:image/png;base64," + other.data + "'; await img2.decode();"
            " const c2 = document.createElement('canvas'); c2.width = img2.width; c2.height = img2.height;"
            " const g2 = c2.getContext('2d'); g2.drawImage(img2, 0, 0);"
            " const a = g.getImageData(%d, %d, %d, %d).data, b = g2.getImageData(%d, %d, %d, %d).data; let n = 0;"
            " for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) > 30 || Math.abs(a[i + 1] - b[i + 1]) > 30"
            " || Math.abs(a[i + 2] - b[i + 2]) > 30) ++n; return n / (a.length / 4);" % (x, y, w, h, x, y, w, h))
