#!/usr/bin/env python3
"""Opens an HTML page in headless Chromium and reports what a reader would see broken.

    check_report.py --chromium PATH --root DIR --page REL [--sheets N] [--timeout S]

Serves DIR over HTTP on 127.0.0.1 (so the page's relative links resolve as they do from disk,
and a canvas may read the page's own images), loads DIR/REL in Chromium driven through the
DevTools protocol over a pipe (--remote-debugging-pipe; python3's standard library only), and
prints one line per problem:

- "image did not load: SRC": an <img> that is not complete or has no pixels;
- "request failed: URL (...)": a request the server answered with a status >= 400, or that failed;
- "script error: ...": an uncaught exception, or an error on the console;
- "broken link: HREF (status)": a local link whose target the server does not have;
- "figure cut off: SRC (...)": a figure (an <img> inside .figs) with ink within kEdgeBandPx of
  its border, i.e. drawn content running off the image (or crammed against its edge);
  make_report.py's layout keeps every artist 1.08 font sizes (15 px) from the edge;
- with --sheets N: "sheets: ..." unless the page shows exactly N snapshot sheets (.sheets figure,
  captioned with a trial key) and the trials table links each shown trial to its sheet.

Exit status 0 when there is no problem, 1 when there is one, 2 when the check itself could not
run (bad arguments, Chromium not starting or not answering).
"""

import argparse
import functools
import http.server
import json
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time

# Ink within this many pixels of a figure's border means content was cut at that border. A title
# cut between two words still leaves ink this close: a space of the 12 pt title at 100 dpi is
# about 5 px. Nothing drawn by make_report.py comes closer than tight_layout's 15 px pad.
kEdgeBandPx = 8
# A pixel is ink when its darkest channel is below this (out of 255): black text and the plot
# colours, not the white background or antialiasing haze.
kInkLevel = 160

# Run in the page once it has loaded; resolves to what the checks need.
PAGE_CHECKS = """
(async (band, inkLevel) => {
  const images = [...document.images].map(img => ({
    src: img.getAttribute('src'), complete: img.complete,
    width: img.naturalWidth, height: img.naturalHeight}));
  const figures = [];
  for (const img of document.querySelectorAll('.figs img')) {
    const w = img.naturalWidth, h = img.naturalHeight;
    if (!img.complete || w === 0 || h === 0) continue;
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const g = canvas.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, w, h).data;
    const edges = {left: 0, right: 0, top: 0, bottom: 0};
    for (let y = 0; y < h; ++y) {
      for (let x = 0; x < w; ++x) {
        const i = 4 * (y * w + x);
        if (d[i + 3] === 0 || Math.min(d[i], d[i + 1], d[i + 2]) >= inkLevel) continue;
        if (x < band) ++edges.left;
        if (x >= w - band) ++edges.right;
        if (y < band) ++edges.top;
        if (y >= h - band) ++edges.bottom;
      }
    }
    figures.push({src: img.getAttribute('src'), width: w, height: h, edges});
  }
  const links = [];
  for (const a of document.querySelectorAll('a[href]')) {
    const href = a.getAttribute('href');
    if (/^[a-z]+:/i.test(href) || href.startsWith('#')) continue;
    let status = 0;
    try { status = (await fetch(href, {method: 'HEAD'})).status; } catch (e) { status = -1; }
    links.push({href, status});
  }
  const sheets = [...document.querySelectorAll('.sheets figure')].map(f => ({
    key: (f.querySelector('figcaption') || {}).textContent,
    img: (f.querySelector('img') || {src: ''}).getAttribute('src'),
    link: (f.querySelector('a') || {getAttribute: () => null}).getAttribute('href')}));
  const trials = [];
  for (const table of document.querySelectorAll('table')) {
    const head = [...table.querySelectorAll('tr:first-child th')].map(th => th.textContent);
    const keyColumn = head.indexOf('key'), sheetColumn = head.indexOf('sheet');
    if (keyColumn < 0 || sheetColumn < 0) continue;
    for (const row of [...table.rows].slice(1)) {
      const link = row.cells[sheetColumn].querySelector('a');
      trials.push({key: row.cells[keyColumn].textContent,
                   sheet: link ? link.getAttribute('href') : null});
    }
  }
  return {title: document.title, images, figures, links, sheets, trials};
})(%d, %d)
"""


class CheckError(Exception):
    """The check could not run (not a problem of the page)."""


class DevTools:
    """Chromium's DevTools protocol over --remote-debugging-pipe: JSON messages ending in NUL,
    commands written to the browser's fd 3, answers and events read from its fd 4."""

    def __init__(self, chromium, profile_dir):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def wire_fds():  # in the child: the pipe ends become fds 3 and 4
            high_r, high_w = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-extensions", "--hide-scrollbars", "--mute-audio",
                 f"--user-data-dir={profile_dir}", "--remote-debugging-pipe", "about:blank"]
        try:
            self._process = subprocess.Popen([chromium] + flags, stdin=subprocess.DEVNULL,
                                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                             pass_fds=(3, 4), preexec_fn=wire_fds)
        except OSError as e:
            raise CheckError(f"cannot start {chromium}: {e.strerror}")
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._messages = queue.Queue()
        self._stderr = []
        self._next_id = 0
        self.events = []
        threading.Thread(target=self._read, daemon=True).start()
        threading.Thread(target=self._read_stderr, daemon=True).start()

    def _read(self):
        buffer = b""
        while True:
            chunk = os.read(self._from_browser, 1 << 16)
            if not chunk:
                self._messages.put(None)
                return
            buffer += chunk
            while b"\0" in buffer:
                message, buffer = buffer.split(b"\0", 1)
                self._messages.put(json.loads(message))

    def _read_stderr(self):
        for line in self._process.stderr:
            self._stderr.append(line.decode(errors="replace").rstrip())

    def stderr_tail(self):
        return "\n".join(self._stderr[-10:])

    def _next_message(self, deadline):
        try:
            message = self._messages.get(timeout=max(0.0, deadline - time.monotonic()))
        except queue.Empty:
            return None
        if message is None:
            raise CheckError("Chromium closed the DevTools pipe:\n" + self.stderr_tail())
        return message

    def call(self, method, params=None, session=None, timeout=30.0):
        """Sends a command and returns its result; events that arrive meanwhile are kept."""
        self._next_id += 1
        command = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            command["sessionId"] = session
        os.write(self._to_browser, json.dumps(command).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            message = self._next_message(deadline)
            if message is None:
                raise CheckError(f"no answer to {method} within {timeout:.0f} s")
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise CheckError(f"{method}: {message['error'].get('message')}")
                return message.get("result", {})
            self.events.append(message)

    def wait_for_event(self, method, session, timeout):
        deadline = time.monotonic() + timeout
        while True:
            for event in self.events:
                if event.get("method") == method and event.get("sessionId") == session:
                    return
            message = self._next_message(deadline)
            if message is None:
                raise CheckError(f"no {method} within {timeout:.0f} s")
            self.events.append(message)

    def close(self):
        try:
            self.call("Browser.close", timeout=5.0)
        except CheckError:
            pass
        try:
            self._process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(root):
    """An HTTP server for root on a free port of 127.0.0.1, answering from a thread."""
    handler = functools.partial(QuietHandler, directory=root)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def load_page(chromium, url, timeout):
    """Loads url in a fresh headless Chromium; returns (page check results, DevTools events)."""
    profile = tempfile.mkdtemp(prefix="check_report_profile.")
    browser = DevTools(chromium, profile)
    try:
        target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.call("Target.attachToTarget",
                               {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            browser.call(f"{domain}.enable", session=session)
        browser.call("Page.navigate", {"url": url}, session=session)
        browser.wait_for_event("Page.loadEventFired", session, timeout)
        result = browser.call("Runtime.evaluate", {
            "expression": PAGE_CHECKS % (kEdgeBandPx, kInkLevel), "awaitPromise": True,
            "returnByValue": True}, session=session, timeout=timeout)
        if "exceptionDetails" in result:
            raise CheckError("the page checks threw: " +
                             json.dumps(result["exceptionDetails"].get("exception", {}))[:300])
        return result["result"]["value"], [e for e in browser.events
                                           if e.get("sessionId") == session]
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)


def event_problems(events):
    problems = []
    urls, ignored = {}, set()
    for event in events:
        method, params = event.get("method"), event.get("params", {})
        if method == "Network.requestWillBeSent":
            urls[params["requestId"]] = params["request"]["url"]
            # The link checks report their own failures; the favicon is the browser's request,
            # not the page's.
            if (params["request"]["method"] == "HEAD" or
                    params["request"]["url"].endswith("/favicon.ico")):
                ignored.add(params["requestId"])
        elif params.get("requestId") in ignored:
            continue
        elif method == "Network.responseReceived" and params["response"]["status"] >= 400:
            problems.append(f"request failed: {params['response']['url']} "
                            f"(HTTP {params['response']['status']})")
        elif method == "Network.loadingFailed" and not params.get("canceled"):
            problems.append(f"request failed: {urls.get(params['requestId'], '?')} "
                            f"({params.get('errorText')})")
        elif method == "Runtime.exceptionThrown":
            details = params["exceptionDetails"]
            text = (details.get("exception") or {}).get("description") or details.get("text")
            problems.append(f"script error: {text.splitlines()[0] if text else '?'}")
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            problems.append(f"script error: console.{params['type']}: {text}")
        elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
            entry = params["entry"]
            # A failed resource load is already reported from the network events.
            if entry.get("source") != "network":
                problems.append(f"script error: {entry['text']} ({entry.get('url', '')})")
    return problems


def page_problems(page, expected_sheets):
    problems = []
    for img in page["images"]:
        if not img["complete"] or img["width"] == 0 or img["height"] == 0:
            problems.append(f"image did not load: {img['src']}")
    for link in page["links"]:
        if link["status"] != 200:
            problems.append(f"broken link: {link['href']} (status {link['status']})")
    for figure in page["figures"]:
        cut = [f"{side} {count}" for side, count in figure["edges"].items() if count]
        if cut:
            problems.append(f"figure cut off: {figure['src']} ({figure['width']} x "
                            f"{figure['height']} px; ink pixels within {kEdgeBandPx} px of the "
                            f"edge: {', '.join(cut)})")
    if expected_sheets is not None:
        sheets = page["sheets"]
        if len(sheets) != expected_sheets:
            problems.append(f"sheets: {len(sheets)} snapshot sheets shown, want {expected_sheets}")
        linked = {t["key"]: t["sheet"] for t in page["trials"]}
        for sheet in sheets:
            if sheet["link"] != sheet["img"]:
                problems.append(f"sheets: {sheet['key']}: the image is not a link to its sheet")
            if sheet["key"] not in linked:
                problems.append(f"sheets: {sheet['key']} is not in the trials table")
            elif linked[sheet["key"]] != sheet["img"]:
                problems.append(f"sheets: the trials table links {sheet['key']} to "
                                f"{linked[sheet['key']]}, not to {sheet['img']}")
        shown = {s["key"] for s in sheets}
        for key, sheet in linked.items():
            if sheet is not None and key not in shown:
                problems.append(f"sheets: {key} links a sheet the page does not show")
    return problems


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--chromium", required=True, help="the Chromium executable")
    parser.add_argument("--root", required=True, help="folder served over HTTP")
    parser.add_argument("--page", required=True, help="the page, relative to --root")
    parser.add_argument("--sheets", type=int, help="snapshot sheets the page must show")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds to load the page")
    args = parser.parse_args(argv)
    if not os.path.isfile(os.path.join(args.root, args.page)):
        print(f"check_report: error: {os.path.join(args.root, args.page)}: no such file",
              file=sys.stderr)
        return 2
    server = serve(os.path.abspath(args.root))
    url = f"http://127.0.0.1:{server.server_address[1]}/{args.page}"
    try:
        page, events = load_page(args.chromium, url, args.timeout)
    except CheckError as e:
        print(f"check_report: error: {e}", file=sys.stderr)
        return 2
    finally:
        server.shutdown()
    problems = event_problems(events) + page_problems(page, args.sheets)
    print(f"check_report: {url}: '{page['title']}': {len(page['images'])} images "
          f"({len(page['figures'])} figures checked for cut-off content), {len(page['links'])} "
          f"local links, {len(page['sheets'])} snapshot sheets; {len(problems)} problems")
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
