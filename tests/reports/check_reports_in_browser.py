#!/usr/bin/python3
"""Loads reports in headless Chromium and fails on what a reader would see as broken.

    check_reports_in_browser.py [--screenshots DIR] [--chromium PATH] REPORT.html|DIR ...

A directory stands for every report.html and index.html (a run's front page) below it. For each
report: a console error, an uncaught exception or a failed load (Chromium logs a missing image as
an error) fails; so does an <img> that did not load, a <figure> without a loaded image, an image
whose pixels are all one colour (an empty figure), or a link to a file that does not exist. A
full-page screenshot is kept per report (DIR/<name>.png, the report's folder names joined by '_',
then _index for a front page). Chromium is driven over --remote-debugging-pipe with the DevTools
protocol, so nothing beyond Debian's chromium and Python's standard library is needed.
Exit status: 0 all reports fine, 1 some report failed (each problem printed), 2 bad usage.
"""
import argparse
import base64
import json
import os
import subprocess
import sys
import tempfile
import time
import urllib.parse

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--allow-file-access-from-files", "--hide-scrollbars", "--window-size=1200,900",
         "--remote-debugging-pipe"]

# Runs in the page once it loaded: every image and figure, and whether each image has more than
# one colour (drawn on a canvas; file pages may read their own folder's images).
PAGE_CHECK = r"""
(() => {
  const problems = [];
  const images = Array.from(document.images);
  for (const img of images) {
    const src = img.getAttribute('src');
    if (!img.complete || img.naturalWidth === 0 || img.naturalHeight === 0) {
      problems.push('image did not load: ' + src);
      continue;
    }
    try {
      const canvas = document.createElement('canvas');
      canvas.width = img.naturalWidth; canvas.height = img.naturalHeight;
      const ctx = canvas.getContext('2d');
      ctx.drawImage(img, 0, 0);
      const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      let varied = false;
      for (let i = 4; i < data.length && !varied; i += 4) {
        varied = data[i] !== data[0] || data[i + 1] !== data[1] || data[i + 2] !== data[2];
      }
      if (!varied) problems.push('image is a single colour (empty figure): ' + src);
    } catch (e) {
      problems.push('cannot read the pixels of ' + src + ': ' + e);
    }
  }
  for (const figure of document.querySelectorAll('figure')) {
    if (!figure.querySelector('img')) problems.push('figure without an image: ' +
                                                   figure.textContent.slice(0, 80));
  }
  return JSON.stringify({problems: problems, images: images.length,
                         links: Array.from(document.links).map(a => a.href),
                         figures: document.querySelectorAll('figure').length,
                         title: document.title});
})()
"""


class DevTools:
    """The DevTools protocol over Chromium's pipe (fd 3 in, fd 4 out, messages end in NUL)."""

    def __init__(self, chromium, user_data_dir):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()

        def fds():  # in the child: the pipe ends as inheritable fds 3 and 4
            read_end, write_end = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(read_end, 3)
            os.dup2(write_end, 4)

        self.proc = subprocess.Popen(
            [chromium] + FLAGS + ["--user-data-dir=" + user_data_dir, "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            close_fds=False, preexec_fn=fds)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            reply = self.read(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def read(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("no answer from Chromium")
            chunk = os.read(self.from_child, 1 << 20)
            if not chunk:
                raise RuntimeError("Chromium closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def wait_for(self, method, timeout=60):
        deadline = time.time() + timeout
        while True:
            for e in self.events:
                if e.get("method") == method:
                    return e
            self.events.append(self.read(deadline))

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self.to_child)
        os.close(self.from_child)


def link_problems(links):
    """Links to local files (a front page's links to the scenarios' reports) that do not exist."""
    out = []
    for link in links:
        url = urllib.parse.urlparse(link)
        if url.scheme == "file" and not os.path.exists(urllib.parse.unquote(url.path)):
            out.append("link to a missing file: " + urllib.parse.unquote(url.path))
    return out


def event_problems(events):
    out = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            out.append("uncaught exception: " + params["exceptionDetails"].get("text", "?"))
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            out.append("console error: " + " ".join(str(a.get("value", a.get("description", "")))
                                                     for a in params.get("args", [])))
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            entry = params["entry"]
            out.append("error logged: " + entry.get("text", "") + " " + entry.get("url", ""))
    return out


class Browser:
    """One headless Chromium with one page, for every report in turn."""

    def __init__(self, chromium):
        self.profile = tempfile.TemporaryDirectory(prefix="omni3d_chromium_")
        self.tools = DevTools(chromium, self.profile.name)
        page = next(t for t in self.tools.send("Target.getTargets")["targetInfos"]
                    if t["type"] == "page")
        self.session = self.tools.send("Target.attachToTarget",
                                       {"targetId": page["targetId"], "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.tools.send(domain + ".enable", session=self.session)

    def check(self, report, screenshot):
        """The report's problems (empty when fine) and what the page holds."""
        self.tools.events = []
        self.tools.send("Page.navigate", {"url": "file://" + os.path.abspath(report)},
                        session=self.session)
        self.tools.wait_for("Page.loadEventFired")
        result = self.tools.send("Runtime.evaluate", {"expression": PAGE_CHECK,
                                                      "returnByValue": True}, session=self.session)
        state = json.loads(result["result"]["value"])
        shot = self.tools.send("Page.captureScreenshot",
                               {"format": "png", "captureBeyondViewport": True},
                               session=self.session)
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        problems = event_problems(self.tools.events) + state["problems"]
        return problems + link_problems(state["links"]), state

    def close(self):
        self.tools.close()
        self.profile.cleanup()


def reports_in(paths):
    found = []
    for path in paths:
        if os.path.isdir(path):
            for root, _, files in sorted(os.walk(path)):
                for page in ("index.html", "report.html"):
                    if page in files and ".staging" not in root:
                        found.append(os.path.join(root, page))
        else:
            found.append(path)
    return sorted(set(os.path.abspath(f) for f in found))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reports", nargs="+")
    parser.add_argument("--screenshots", default="report_screenshots")
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--min-figures", type=int, default=0,
                        help="fail when the reports together show fewer figures")
    args = parser.parse_args()
    reports = reports_in(args.reports)
    if not reports:
        print("no report.html found in " + " ".join(args.reports))
        return 1
    os.makedirs(args.screenshots, exist_ok=True)
    failed, figures = 0, 0
    browser = Browser(args.chromium)
    try:
        for report in reports:
            name = "_".join(os.path.dirname(os.path.abspath(report)).split(os.sep)[-2:])
            if os.path.basename(report) != "report.html":  # a front page beside its report
                name += "_" + os.path.splitext(os.path.basename(report))[0]
            screenshot = os.path.join(args.screenshots, name + ".png")
            problems, state = ["no such file"], {}
            if os.path.isfile(report):
                problems, state = browser.check(report, screenshot)
            figures += state.get("figures", 0)
            print("%s %s: %d images, %d figures, screenshot %s" % (
                "FAIL" if problems else "ok", report, state.get("images", 0),
                state.get("figures", 0), screenshot))
            for p in problems:
                print("    " + p)
            failed += 1 if problems else 0
    finally:
        browser.close()
    if figures < args.min_figures:
        print("FAIL: %d figures in all, fewer than %d" % (figures, args.min_figures))
        failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
