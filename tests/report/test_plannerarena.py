#!/usr/bin/env python3
"""Opens a benchmark database in Planner Arena itself, as an OMPL user would, and checks what the pages show.

Serves DB with scripts/plannerarena.sh (Debian 12's ompl-plannerarena app, patched to run without R's pool) and
drives headless Chromium over the DevTools protocol:
  - "Overall performance", for every problem in the database, lists every planner run on it and draws its plot;
  - "Progress", on the first problem with progress, shows the attribute "best cost", lists every planner that logged
    progress and, with all of them selected, draws the cost plot.
The Progress page's screenshot is written to SCREENSHOT.

  /usr/bin/python3 tests/report/test_plannerarena.py SOURCE_DIR DB SCREENSHOT

Exits 77 (skipped) if Chromium, Rscript or python3-websocket is missing (`bash scripts/plannerarena.sh --install`
installs them; the README's test command does).
"""
import base64
import json
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import urllib.request

try:
    import websocket  # python3-websocket
except ImportError:
    websocket = None

TIMEOUT = 120.0  # seconds for the app to start and for each page to render (R loads slowly on a busy machine)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_http(url, process, deadline):
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"{url}: the server exited with {process.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=2) as response:
                return response.read().decode()
        except OSError:
            time.sleep(0.5)
    raise RuntimeError(f"{url}: no answer within {TIMEOUT} s")


class Page:
    """One Chromium tab, driven over the DevTools protocol."""

    def __init__(self, debug_port, deadline):
        targets = []
        while not targets:
            if time.monotonic() > deadline:
                raise RuntimeError("Chromium opened no page")
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{debug_port}/json/list", timeout=2) as response:
                    targets = [t for t in json.load(response) if t.get("type") == "page"]
            except OSError:
                time.sleep(0.5)
        self.socket = websocket.create_connection(targets[0]["webSocketDebuggerUrl"], timeout=TIMEOUT,
                                                  suppress_origin=True)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message["result"]

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def wait_for(self, expression, what):
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.25)
        raise AssertionError(f"Planner Arena: {what} did not appear within {TIMEOUT} s")


# A rendered Shiny plot is an <img> with a data URI inside the output's <div>.
PLOT_DRAWN = """(() => {{ const img = document.querySelector('#{0} img');
    return img !== null && img.complete && img.naturalWidth > 100 && img.naturalHeight > 100; }})()"""
# The planner checkboxes of a page list exactly these names (a JSON array, sorted).
PLANNERS_LISTED = """JSON.stringify(Array.from(document.querySelectorAll('#{0} input[type=checkbox]'))
    .map(box => box.parentElement.textContent.trim()).sort()) == JSON.stringify({1})"""


def planner_names(db):
    """Per problem, the planners run on it and those of them that logged progress (the Progress page's), by
    Planner Arena's display names (it drops the "geometric_" prefix)."""
    runs = ("SELECT DISTINCT e.name, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
            "JOIN experiments e ON r.experimentid = e.id")
    with sqlite3.connect(db) as connection:
        ran, logged = ({}, {})
        for names, query in ((ran, runs), (logged, runs + " WHERE EXISTS (SELECT 1 FROM progress g WHERE "
                                                               "g.runid = r.id)")):
            for problem, planner in connection.execute(query):
                names.setdefault(problem, set()).add(planner.replace("geometric_", "", 1))
    return ran, logged


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    source, db, screenshot = sys.argv[1:]
    chromium = shutil.which("chromium")
    if chromium is None or shutil.which("Rscript") is None or websocket is None:
        print("skipped: needs chromium, Rscript and python3-websocket (bash scripts/plannerarena.sh --install)")
        return 77
    planners, progress_planners = planner_names(db)
    app_port, debug_port = free_port(), free_port()
    deadline = time.monotonic() + TIMEOUT
    # (Chromium's helper processes may still be writing to its profile as they exit.)
    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as profile, \
            tempfile.TemporaryFile("w+") as server_log:
        server = subprocess.Popen(["bash", os.path.join(source, "scripts", "plannerarena.sh"), db],
                                  env=dict(os.environ, PORT=str(app_port)), cwd=source, start_new_session=True,
                                  stdout=server_log, stderr=subprocess.STDOUT)
        browser = None
        try:
            url = f"http://127.0.0.1:{app_port}/"
            assert "<title>Planner Arena</title>" in wait_for_http(url, server, deadline)
            browser = subprocess.Popen([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                                        "--disable-dev-shm-usage", f"--user-data-dir={profile}",
                                        f"--remote-debugging-port={debug_port}", "--window-size=1400,1000", url],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
            page = Page(debug_port, deadline)
            page.call("Runtime.enable")

            # Overall performance: for every problem, its plot and its planners.
            page.wait_for("typeof $ !== 'undefined' && !!($('#perf_problem')[0] || {}).selectize",
                          "the Overall performance page")
            for problem in sorted(planners):
                page.evaluate(f"$('#perf_problem')[0].selectize.setValue({json.dumps(problem)})")
                page.wait_for(f"{PLANNERS_LISTED.format('perf_planners', json.dumps(sorted(planners[problem])))}",
                              f"{problem}'s planners {sorted(planners[problem])} on Overall performance")
                page.wait_for(PLOT_DRAWN.format("perf_plot"), f"{problem}'s Overall performance plot")

            # Progress: the planners that logged progress and, with all of them selected, the cost plot.
            problem = sorted(progress_planners)[0]
            page.evaluate("void $('a[data-value=\"progress\"]').tab('show')")
            page.wait_for("!!($('#prog_problem')[0] || {}).selectize", "the Progress page")
            page.evaluate(f"$('#prog_problem')[0].selectize.setValue({json.dumps(problem)})")
            page.wait_for(PLANNERS_LISTED.format("prog_planners", json.dumps(sorted(progress_planners[problem]))),
                          f"{problem}'s planners {sorted(progress_planners[problem])} on Progress")
            attribute = page.evaluate("$('#progress').val()")
            assert attribute == "best_cost", f"the Progress page's attribute is {attribute}, not best_cost"
            page.evaluate("document.querySelectorAll('#prog_planners input[type=checkbox]')"
                          ".forEach(box => { if (!box.checked) box.click(); })")
            page.wait_for(PLOT_DRAWN.format("prog_plot"), "the Progress page's cost plot")
            time.sleep(2.0)  # each planner checked redraws the plot: let the last drawing land
            page.wait_for(PLOT_DRAWN.format("prog_plot"), "the Progress page's cost plot")
            shot = page.call("Page.captureScreenshot", format="png")
            with open(screenshot, "wb") as out:
                out.write(base64.b64decode(shot["data"]))
        except Exception:
            server_log.seek(0)
            print("Planner Arena's output:\n" + server_log.read(), file=sys.stderr)
            raise
        finally:
            if browser is not None:
                os.killpg(browser.pid, 9)
                browser.wait()
            os.killpg(server.pid, 15)
            server.wait()
    print(f"Planner Arena shows {db}: {len(planners)} problems, each with its "
          f"{'/'.join(str(len(p)) for p in planners.values())} planners and its plot; the cost plot ({screenshot})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
