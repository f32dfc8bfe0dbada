#!/usr/bin/python3
"""The operations page of `uavmarl serve` in a real headless browser (Debian's chromium).

Starts a live server and a replay server, loads the page in chromium, and checks from the
DOM after its scripts ran that every UAV, depot and clinic is drawn, that a request entered
with POST appears as a task, and that replay moves the UAVs to their recorded cells (dumped
at two steps). Takes the screenshots core/serve/README.md shows (serve-live.png, serve-replay.png)
into OUT_DIR; --update-reference copies them to results/reference/.

usage: browser_test.py UAVMARL_BINARY OUT_DIR [--update-reference]
Exits 77 (ctest's skip code) only when chromium is not installed or cannot render even a
plain page on this machine (printed; UAVMARL_REQUIRE_BROWSER=1 makes that a failure).
"""
import html.parser
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import urllib.request

import h5py

SKIP = 77
BROWSER_TIMEOUT_S = 90
REPLAY_STEP = 25


class Dom(html.parser.HTMLParser):
    """Elements by id, with their attributes, the body's attributes, and the texts."""

    def __init__(self, text):
        super().__init__()
        self.by_id = {}
        self.body = {}
        self.texts = []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        attributes["_tag"] = tag
        if tag == "body":
            self.body = attributes
        if "id" in attributes:
            self.by_id[attributes["id"]] = attributes

    def handle_data(self, data):
        if data.strip():
            self.texts.append(data.strip())


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


class Server:
    """`uavmarl serve ARGS` in the background, at the port it prints."""

    def __init__(self, binary, args, cwd):
        self.process = subprocess.Popen([binary, "serve", "--port", "0", *args], cwd=cwd,
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        line = self.process.stdout.readline()
        match = re.search(r"at (http://127\.0\.0\.1:\d+/)", line)
        if not match:
            self.process.kill()
            fail("no address line from uavmarl serve: " + line + self.process.stdout.read())
        self.url = match.group(1)

    def get(self, path):
        with urllib.request.urlopen(self.url + path.lstrip("/"), timeout=10) as r:
            return json.load(r)

    def post(self, path, body):
        request = urllib.request.Request(self.url + path.lstrip("/"), data=json.dumps(body).encode(),
                                         headers={"Content-Type": "application/json"}, method="POST")
        with urllib.request.urlopen(request, timeout=10) as r:
            return r.status, json.load(r)

    def stop(self):
        self.process.send_signal(signal.SIGINT)
        code = self.process.wait(timeout=20)
        check(code == 130, f"uavmarl serve exited {code} on SIGINT, not 130")


def chromium(*args):
    profile = tempfile.mkdtemp(prefix="uavmarl-chromium-")
    command = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--no-first-run", "--disable-extensions", f"--user-data-dir={profile}",
               "--virtual-time-budget=4000", *args]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=BROWSER_TIMEOUT_S)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    return result


def dump_dom(url):
    result = chromium("--dump-dom", url)
    check(result.returncode == 0 and "<svg" in result.stdout,
          f"chromium --dump-dom {url} failed ({result.returncode}): {result.stderr[-2000:]}")
    dom = Dom(result.stdout)
    check(dom.body.get("data-ready") == "1", f"the page's scripts did not finish on {url}")
    return dom


def screenshot(url, path):
    result = chromium(f"--screenshot={path}", "--window-size=1300,860", url)
    check(result.returncode == 0 and os.path.getsize(path) > 10000,
          f"chromium --screenshot {url} failed ({result.returncode}): {result.stderr[-2000:]}")


def check_drawing(dom, state, where):
    for uav in state["uavs"]:
        node = dom.by_id.get(f"uav-{uav['id']}")
        check(node is not None, f"{where}: UAV {uav['id']} is not drawn")
        check(node["data-cell"] == f"{uav['cell'][0]},{uav['cell'][1]}",
              f"{where}: UAV {uav['id']} drawn at {node['data-cell']}, state says {uav['cell']}")
    for facility in state["facilities"]:
        node = dom.by_id.get(f"{facility['kind']}-{facility['index']}")
        check(node is not None and node["data-kind"] == facility["kind"],
              f"{where}: {facility['kind']} {facility['name']} is not drawn")
        check(facility["name"] in dom.texts, f"{where}: {facility['name']} has no label")
    for task in state["tasks"]:
        check(f"task-{task['id']}" in dom.by_id, f"{where}: task {task['id']} is not drawn")


def live(binary, work, out_dir):
    server = Server(binary, ["--policy", "greedy", "--fleet", "6", "--serve.start_paused",
                             "--serve.seed", "2"], work)
    try:
        server.post("/api/control", {"action": "step", "steps": 30})
        status, created = server.post("/api/requests", {"clinic": "CHU Brugmann", "urgency": "critical"})
        check(status == 201, f"POST /api/requests answered {status}")
        state = server.get("/api/state")
        # ?events=1: the page draws the fetched state, takes the stream's first event (the
        # whole state) and closes it, so the headless browser's virtual time can run out.
        page = server.url + "?events=1"
        dom = dump_dom(page)
        check(dom.body.get("data-events") == "1", "the page got no event from /api/events")
        check_drawing(dom, state, "live page")
        task = dom.by_id.get(f"task-{created['id']}")
        check(task is not None, f"the entered request (task {created['id']}) does not appear")
        check(task["data-urgency"] == "critical" and task["data-target"] == "CHU Brugmann",
              f"task {created['id']} is drawn as {task}")
        check(f"task-row-{created['id']}" in dom.by_id, "the entered request is not in the task list")
        screenshot(page, os.path.join(out_dir, "serve-live.png"))
        # Running, the page follows the stream: each step's delta reaches the drawing.
        server.post("/api/control", {"action": "speed", "steps_per_second": 20})
        server.post("/api/control", {"action": "resume"})
        dom = dump_dom(server.url + "?events=6")
        server.post("/api/control", {"action": "pause"})
        first, last = int(dom.body["data-first-step"]), int(dom.body["data-step"])
        check(dom.body.get("data-events") == "6" and last > first,
              f"the page did not follow the steps: {dom.body}")
        for i in range(len(state["uavs"])):
            x, y = map(int, dom.by_id[f"uav-{i}"]["data-cell"].split(","))
            check(0 <= x < state["grid"]["width"] and 0 <= y < state["grid"]["height"],
                  f"UAV {i} drawn outside the grid after the deltas")
        print(f"live page: {len(state['uavs'])} UAVs, {len(state['facilities'])} facilities, "
              f"{len(state['tasks'])} tasks drawn; request {created['id']} shown; followed the "
              f"stream from step {first} to {last}")
    finally:
        server.stop()


def replay(binary, work, out_dir):
    record = subprocess.run([binary, "eval", "--policy", "greedy", "--episodes", "1", "--record", "1",
                             "--fleet", "6", "--seed", "2", "--out", "greedy.h5", "--quiet"],
                            cwd=work, capture_output=True, text=True)
    check(record.returncode == 0, "uavmarl eval --record failed: " + record.stdout + record.stderr)
    with h5py.File(os.path.join(work, "greedy.h5"), "r") as f:
        positions = f["eval/trajectories/0/positions"][...]
    server = Server(binary, ["--replay", "greedy.h5", "--serve.start_paused"], work)
    try:
        cells = {}
        for step in (0, REPLAY_STEP):
            dom = dump_dom(server.url + f"?step={step}&events=1")
            state = server.get("/api/state")
            check(state["step"] == step, f"?step={step} left the replay at step {state['step']}")
            check_drawing(dom, state, f"replay at step {step}")
            cells[step] = [dom.by_id[f"uav-{i}"]["data-cell"] for i in range(len(state["uavs"]))]
            recorded = [f"{x},{y}" for x, y in positions[step]]
            check(cells[step] == recorded,
                  f"replay step {step}: UAVs drawn at {cells[step]}, recorded at {recorded}")
        check(cells[0] != cells[REPLAY_STEP], "replay did not move the UAVs")
        screenshot(server.url + f"?step={REPLAY_STEP}&events=1", os.path.join(out_dir, "serve-replay.png"))
        print(f"replay page: UAVs at their recorded cells at steps 0 and {REPLAY_STEP}")
    finally:
        server.stop()


def main():
    if shutil.which("chromium") is None:
        print("chromium is not installed: skipped (scripts/setup.sh installs it)")
        return 1 if os.environ.get("UAVMARL_REQUIRE_BROWSER") == "1" else SKIP
    # Whether chromium runs here at all, on a page that uses nothing of uavmarl's: a machine
    # where it cannot start (a container without what it needs) is the environment's
    # failure, reported with chromium's own words and skipped unless
    # UAVMARL_REQUIRE_BROWSER=1; once it runs, every check of the page must pass.
    try:
        probe = chromium("--dump-dom", "data:text/html,<p id=probe>ok</p>")
        runs = probe.returncode == 0 and 'id="probe"' in probe.stdout
        reason = f"exit {probe.returncode}: {probe.stderr[-2000:]}"
    except subprocess.TimeoutExpired:
        runs, reason = False, f"no answer in {BROWSER_TIMEOUT_S} s"
    if not runs:
        print(f"chromium does not run on this machine ({reason})", file=sys.stderr)
        if os.environ.get("UAVMARL_REQUIRE_BROWSER") == "1":
            return 1
        print("SKIP: chromium cannot render a page here (see above)")
        return SKIP
    binary, out_dir = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    os.makedirs(out_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        live(binary, work, out_dir)
        replay(binary, work, out_dir)
    if "--update-reference" in sys.argv[3:]:
        reference = os.path.join(os.path.dirname(__file__), "..", "..", "..", "results", "reference")
        os.makedirs(reference, exist_ok=True)
        for name in ("serve-live.png", "serve-replay.png"):
            shutil.copy(os.path.join(out_dir, name), os.path.join(reference, name))
    print("screenshots:", out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
