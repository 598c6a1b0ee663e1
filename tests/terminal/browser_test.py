#!/usr/bin/python3
"""The operator terminal in a real browser (Debian chromium, headless, driven by chromedriver
through Selenium) against a real `guidefleet serve` with four real simulated workers.

usage: browser_test.py GUIDEFLEET_BINARY SCREENSHOT_DIR

Checks, in order: the page shows four robot tiles; a request appears and is focused; an invalid
target shows the reason and sends nothing (and the orchestrator refuses it if sent anyway); a
click on an object, a click on a target and Enter deliver the action and the worker executes it
(the tile's objects move); a reload keeps the queue; two operator pages never answer the same
request; the text client lists and answers; the reports are served live; a foreign page in the
operator's own browser can neither read nor drive the terminal, and a page without the token is
told how to come in. Saves screenshots into SCREENSHOT_DIR.
"""
import json
import sqlite3
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest
import http.server
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from chromium import Browser, free_port  # noqa: E402
from dds_domain import exclusive_domain  # noqa: E402
from waiting import wait_for  # noqa: E402
from terminal_access import get_json, page_address, tokens  # noqa: E402
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

BINARY = None
SHOTS = None



def browser():
    """A headless Chromium page; its chromedriver goes with it (see tests/support/chromium.py)."""
    b = Browser()
    b.driver.gf_browser = b
    return b.driver


def quit_browser(driver):
    driver.gf_browser.quit()


class TerminalInTheBrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="gf-browser-")
        cls.db = os.path.join(cls.tmp.name, "terminal.db")
        cls.port = free_port()
        cls.url = f"http://127.0.0.1:{cls.port}/"
        cls.log = open(os.path.join(cls.tmp.name, "serve.log"), "w")
        cls.token_file = os.path.join(cls.tmp.name, "tokens.json")
        cls.serve = subprocess.Popen(
            [BINARY, "serve", "--robots", "4", "--operator", "human", "--suggest", "--port", str(cls.port),
             "--operator-names", "first,second,cli", "--token-file", cls.token_file,
             "--domain", str(exclusive_domain()), "--db", cls.db],
            stdout=cls.log, stderr=subprocess.STDOUT)
        cls.addClassCleanup(cls.stop_serve)  # runs even when the rest of setUpClass fails
        cls.tokens = tokens(cls.token_file)
        wait_for("the terminal to listen", lambda: cls.fetch_snapshot() is not None, 60)
        wait_for("four workers", lambda: len(cls.fetch_snapshot()["robots"]) == 4, 60)
        subprocess.run([BINARY, "submit", "--db", cls.db] +
                       [f"builtin:paper-s{n}" for n in (1, 5, 8, 9)], check=True,
                       stdout=subprocess.DEVNULL)
        cls.page = browser()
        cls.addClassCleanup(quit_browser, cls.page)
        cls.page.get(page_address(cls.url, cls.tokens["first"]))
        cls.second = None
        cls.ready = True

    @classmethod
    def stop_serve(cls):
        cls.serve.terminate()
        try:
            cls.serve.wait(30)
        except subprocess.TimeoutExpired:
            cls.serve.kill()
        cls.log.close()
        with open(os.path.join(cls.tmp.name, "serve.log")) as f:
            tail = f.read()[-3000:]
        if cls.failed or not cls.ready:
            print("---- guidefleet serve's output (tail) ----\n" + tail)
        cls.tmp.cleanup()

    failed = False
    ready = False  # setUpClass finished

    def run(self, result=None):
        result = super().run(result)
        if result and (result.failures or result.errors):
            type(self).failed = True
        return result

    @classmethod
    def fetch_snapshot(cls):
        return get_json(cls.url + "api/snapshot", cls.tokens["cli"])

    def shot(self, page, name):
        os.makedirs(SHOTS, exist_ok=True)
        page.save_screenshot(os.path.join(SHOTS, name + ".png"))

    # The page redraws its queue and tiles twice a second: read them in one script, never through
    # elements found earlier (they may be gone).
    def focused_id(self, page):
        return page.execute_script(
            "const li = document.querySelector('#queue li.focused'); return li ? li.dataset.id : null;")

    def queue_ids(self, page):
        return page.execute_script(
            "return [...document.querySelectorAll('#queue li[data-id]')].map((li) => li.dataset.id);")

    def message(self, page):
        return page.execute_script("return document.getElementById('message').textContent;")

    def focused_request(self, page):
        rid = wait_for("a focused request", lambda: self.focused_id(page), 120)
        for r in self.fetch_snapshot()["requests"]:
            if r["request_id"] == rid:
                return r
        raise AssertionError(f"focused request {rid} is not open on the server")

    def screen_point(self, page, shelf, x, y):
        """Offset from the scene <svg>'s top left to world (x, y), from the drawn interior."""
        svg = page.find_element(By.ID, "scene")
        interior = svg.find_element(By.CSS_SELECTOR, "polygon")
        pts = [tuple(map(float, p.split(","))) for p in interior.get_attribute("points").split()]
        us, vs = [p[0] for p in pts], [p[1] for p in pts]
        assert shelf["open_side"] == "x_min", "the paper scenes open at x_min"
        u = min(us) + (shelf["y_max"] - y) / (shelf["y_max"] - shelf["y_min"]) * (max(us) - min(us))
        v = min(vs) + (shelf["x_max"] - x) / (shelf["x_max"] - shelf["x_min"]) * (max(vs) - min(vs))
        box = page.execute_script("const b = arguments[0].getBoundingClientRect();"
                                  "return [b.width, b.height];", svg)
        view = list(map(float, page.execute_script(
            "return arguments[0].getAttribute('viewBox');", svg).split()))
        return u * box[0] / view[2], v * box[1] / view[3]

    def click_world(self, page, shelf, x, y):
        svg = page.find_element(By.ID, "scene")
        u, v = self.screen_point(page, shelf, x, y)
        size = svg.size
        ActionChains(page).move_to_element_with_offset(
            svg, int(u - size["width"] / 2), int(v - size["height"] / 2)).click().perform()

    def tile_objects(self, page, robot):
        return page.execute_script(
            "return [...document.querySelectorAll(`.tile[data-robot=\"${arguments[0]}\"] svg .object .body`)]"
            ".map((e) => [e.getAttribute('cx'), e.getAttribute('cy'), e.getAttribute('points')]);", robot)

    @staticmethod
    def free_point_near(scene, poses, obj):
        """A point 7-10 cm from `obj`, on the shelf, clear of every object (so a click there places
        the target instead of selecting something)."""
        shelf = scene["shelf"]
        sizes = {o["name"]: o.get("radius") or math.hypot(o.get("size_x", 0), o.get("size_y", 0)) / 2
                 for o in scene["objects"]}
        for distance in (0.08, 0.1, 0.07):
            for k in range(12):
                a = 2 * math.pi * k / 12
                x, y = obj["x"] + distance * math.cos(a), obj["y"] + distance * math.sin(a)
                if not (shelf["x_min"] + 0.04 < x < shelf["x_max"] - 0.04 and
                        shelf["y_min"] + 0.04 < y < shelf["y_max"] - 0.04):
                    continue
                if all(math.hypot(x - p["x"], y - p["y"]) > sizes[p["name"]] + 0.015 for p in poses):
                    return x, y
        raise AssertionError(f"no free point near {obj['name']}")

    # ---- the checks, in order --------------------------------------------------------------

    def test_1_the_page_shows_four_robot_tiles(self):
        def tiles():
            names = self.page.execute_script(
                "return [...document.querySelectorAll('#fleet .tile')].map((t) => t.dataset.robot);")
            return len(names) == 4 and names
        self.assertEqual(sorted(wait_for("four tiles", tiles, 30)), ["r1", "r2", "r3", "r4"])

    def test_2_a_request_appears_and_is_focused(self):
        request = self.focused_request(self.page)
        wait_for("the claim", lambda: any(
            r["request_id"] == request["request_id"] and r["state"] == "claimed" and
            r["operator"] == "first" for r in self.fetch_snapshot()["requests"]), 10)
        title = self.page.find_element(By.ID, "scene-title").text
        self.assertIn(request["robot_id"], title)
        objects = self.page.find_elements(By.CSS_SELECTOR, "#scene .object")
        self.assertEqual(len(objects), len(request["observation"]["scene"]["objects"]))
        self.shot(self.page, "terminal-queue")

    def test_3_an_invalid_target_shows_the_reason_and_sends_nothing(self):
        request = self.focused_request(self.page)
        scene = request["observation"]["scene"]
        movable = [o for o in scene["objects"] if not o["goal"]]
        self.page.find_element(
            By.CSS_SELECTOR, f'#scene .object[data-name="{movable[0]["name"]}"]').click()
        shelf = scene["shelf"]
        # In front of the shelf's open side: where the hand is, not on the shelf.
        self.click_world(self.page, shelf, shelf["x_min"] - 0.05, (shelf["y_min"] + shelf["y_max"]) / 2)
        message = wait_for("the reason", lambda: self.message(self.page))
        self.assertIn("outside the shelf", message)
        self.shot(self.page, "terminal-invalid-target")
        self.page.find_element(By.TAG_NAME, "body").send_keys(Keys.ENTER)
        time.sleep(1.0)
        still = [r for r in self.fetch_snapshot()["requests"] if r["request_id"] == request["request_id"]]
        self.assertEqual(len(still), 1, "the request must still be open: nothing was sent")
        self.assertEqual(still[0]["state"], "claimed")
        # A client that sends it anyway is refused by the orchestrator, with the reason.
        self.page.execute_script(
            "send({op: 'answer', request_id: arguments[0], object: arguments[1], x: 9.0, y: 9.0});",
            request["request_id"], movable[0]["name"])
        message = wait_for("the orchestrator's refusal",
                           lambda: "refused" in self.message(self.page) and self.message(self.page))
        self.assertIn("off the shelf", message)
        self.page.find_element(By.TAG_NAME, "body").send_keys(Keys.ESCAPE)

    def test_3b_a_staged_suggestion_is_accepted_with_enter_and_recorded_as_such(self):
        # "Later" on the request test 3 left half-edited: the next one comes up with its
        # suggestion staged.
        before = self.focused_request(self.page)["request_id"]
        self.page.find_element(By.TAG_NAME, "body").send_keys("l")
        rid = wait_for("another focused request",
                       lambda: (self.focused_id(self.page) not in (None, before)) and
                       self.focused_id(self.page), 120)
        request = next(r for r in self.fetch_snapshot()["requests"] if r["request_id"] == rid)
        suggestion = request["observation"]["suggestion"]
        action = wait_for("the staged suggestion", lambda: "Suggested:" in self.page.find_element(
            By.ID, "action").text and self.page.find_element(By.ID, "action").text, 10)
        if suggestion["action"] == "push":
            self.assertIn(f"push {suggestion['object']}", action)
            wait_for("the staged target", lambda: self.page.find_elements(By.CSS_SELECTOR, "#scene .target"), 5)
        else:
            self.assertIn("reach for the goal", action)
        self.shot(self.page, "terminal-suggestion-staged")
        self.page.find_element(By.TAG_NAME, "body").send_keys(Keys.ENTER)
        wait_for("the answer to leave the queue", lambda: all(
            r["request_id"] != rid for r in self.fetch_snapshot()["requests"]), 10)

        def recorded():
            with sqlite3.connect(f"file:{self.db}?mode=ro", uri=True) as db:
                row = db.execute("SELECT answer_json FROM guidance_requests WHERE request_id = ?",
                                 (rid,)).fetchone()
            return row and row[0] and json.loads(row[0])
        answer = wait_for("the recorded answer", recorded, 10, 0.25)
        self.assertEqual(answer["basis"], "suggestion")
        self.assertEqual(answer["reach"], suggestion["action"] == "reach")
        if suggestion["action"] == "push":
            self.assertEqual(answer["object"], suggestion["object"])
            self.assertAlmostEqual(answer["x"], suggestion["x"])

    def test_4_object_target_confirm_delivers_the_action_and_the_robot_executes_it(self):
        moved = False
        for attempt in range(4):
            request = self.focused_request(self.page)
            robot = request["robot_id"]
            obs = request["observation"]
            scene = obs["scene"]
            hand = obs["robot"]
            movable = sorted((o for o in obs["objects"]
                              if not next(s for s in scene["objects"] if s["name"] == o["name"])["goal"]),
                             key=lambda o: math.hypot(o["x"] - hand["x"], o["y"] - hand["y"]))
            target_object = movable[attempt % len(movable)]
            shelf = scene["shelf"]
            tx, ty = self.free_point_near(scene, obs["objects"], target_object)
            before = self.tile_objects(self.page, robot)
            self.page.find_element(
                By.CSS_SELECTOR, f'#scene .object[data-name="{target_object["name"]}"]').click()
            self.click_world(self.page, shelf, tx, ty)
            wait_for("the target circle", lambda: self.page.find_elements(By.CSS_SELECTOR, "#scene .target"), 5)
            if attempt == 0:
                self.shot(self.page, "terminal-push-staged")
            self.page.find_element(By.TAG_NAME, "body").send_keys(Keys.ENTER)
            wait_for("the answer to leave the queue", lambda: all(
                r["request_id"] != request["request_id"] for r in self.fetch_snapshot()["requests"]), 10)
            # The robot plans and executes; its outcome arrives on its tile.
            def outcome():
                for r in self.fetch_snapshot()["robots"]:
                    last = r["robot_id"] == robot and r.get("last_action")
                    if last and last.get("object") == target_object["name"]:
                        return last
                return None
            last = wait_for(f"{robot}'s outcome", outcome, 90, 0.25)
            if last.get("outcome") == "succeeded":
                wait_for("the tile's objects to move",
                         lambda: self.tile_objects(self.page, robot) != before, 10)
                moved = True
                self.shot(self.page, "terminal-after-push")
                break
        self.assertTrue(moved, "no push of four succeeded, so nothing moved")

    def test_5_a_reload_keeps_the_queue(self):
        wait_for("requests waiting", lambda: self.fetch_snapshot()["requests"], 120)
        before = self.focused_id(self.page)
        self.page.refresh()
        wait_for("the queue after the reload", lambda: self.queue_ids(self.page), 15)
        server = [r["request_id"] for r in self.fetch_snapshot()["requests"]]
        self.assertEqual(sorted(self.queue_ids(self.page)), sorted(server))
        if before in server:  # the same operator keeps its claim across the reload
            self.assertEqual(wait_for("the focus", lambda: self.focused_id(self.page), 10), before)

    def test_6_two_operator_pages_never_answer_the_same_request(self):
        wait_for("two requests waiting", lambda: len(self.fetch_snapshot()["requests"]) >= 2, 150, 0.5)
        type(self).second = browser()
        type(self).addClassCleanup(quit_browser, self.second)
        self.second.get(page_address(self.url, self.tokens["second"]))
        first = wait_for("the first page's focus", lambda: self.focused_id(self.page), 20)
        second = wait_for("the second page's focus", lambda: self.focused_id(self.second), 20)
        wait_for("both claims", lambda: sum(
            r["state"] == "claimed" for r in self.fetch_snapshot()["requests"]) >= 2, 10)
        self.assertNotEqual(first, second)
        self.shot(self.second, "terminal-second-operator")
        # The second operator tries to answer the first one's request anyway: refused, by name.
        self.second.execute_script("send({op: 'answer', request_id: arguments[0], reach: true});", first)
        message = wait_for("the refusal",
                           lambda: "refused" in self.message(self.second) and self.message(self.second))
        self.assertIn("being answered by first", message)
        self.assertIn(first, [r["request_id"] for r in self.fetch_snapshot()["requests"]])
        # Its owner answers it: it leaves both pages.
        self.page.find_element(By.ID, "reach").click()
        self.page.find_element(By.ID, "send").click()
        wait_for("the answer", lambda: first not in [
            r["request_id"] for r in self.fetch_snapshot()["requests"]], 10)
        wait_for("it to leave the second page", lambda: first not in self.queue_ids(self.second), 10)

    def test_7_the_text_client_lists_and_answers(self):
        wait_for("a pending request", lambda: [r for r in self.fetch_snapshot()["requests"]
                                               if r["state"] != "claimed"], 150, 0.5)
        listed = subprocess.run([BINARY, "queue", "--json", "--port", str(self.port),
                                 "--token-file", self.token_file, "--operator", "cli"],
                                capture_output=True, text=True, check=True)
        requests = json.loads(listed.stdout)
        free = [r for r in requests if r["state"] != "claimed"]
        self.assertTrue(free)
        goal = next(o["name"] for o in free[0]["observation"]["scene"]["objects"] if o["goal"])
        refused = subprocess.run([BINARY, "answer", free[0]["request_id"], "--object", goal,
                                  "--target", "1.5,0.0", "--port", str(self.port),
                                  "--token-file", self.token_file, "--operator", "cli"],
                                 capture_output=True, text=True)
        self.assertEqual(refused.returncode, 1)
        self.assertIn("is the goal", refused.stderr)
        held = [r for r in requests if r["state"] == "claimed"]
        if held:
            taken = subprocess.run([BINARY, "answer", held[0]["request_id"], "--reach",
                                    "--port", str(self.port), "--token", self.tokens["cli"]],
                                   capture_output=True, text=True)
            self.assertEqual(taken.returncode, 1)
            self.assertIn("being answered by", taken.stderr)
        answered = subprocess.run([BINARY, "answer", free[0]["request_id"], "--reach",
                                   "--port", str(self.port), "--token-file", self.token_file,
                                   "--operator", "cli"], capture_output=True, text=True)
        self.assertEqual(answered.returncode, 0, answered.stderr)
        self.assertIn("reach the goal", answered.stdout)

    def test_8_the_reports_are_served_live(self):
        def report():
            return get_json(self.url + "reports.json", self.tokens["cli"], timeout=30)
        # The recorder writes in batches: give the answers above a moment to land.
        live = wait_for("the answers in the live report", lambda: (lambda r: (
            sum(o["answered"] for o in r["operators"]) >= 3 and
            {"first", "cli"} <= {o["operator_id"] for o in r["operators"]} and r))(report()),
            10, 0.5)
        self.assertEqual(len(live["robots"]), 4)  # every robot has states recorded by now
        self.assertEqual({o["operator_id"] for o in live["operators"]} & {"first", "cli"},
                         {"first", "cli"})
        self.page.get(self.url + "reports")
        self.assertEqual(self.page.title, "guidefleet report")
        self.assertTrue(self.page.find_elements(By.CSS_SELECTOR, "svg.chart"))
        self.shot(self.page, "reports-live")

    def test_9_a_foreign_page_in_the_operators_browser_cannot_drive_the_robots(self):
        # A page of another origin (127.0.0.1 on another port: the same site, so the browser even
        # sends the terminal's cookie) tries what an attacker's page would: a WebSocket to the
        # terminal, a cross-site text/plain command, a read of the snapshot.
        attack = f"""<!doctype html><title>evil</title><script>
          window.outcome = {{ws: "pending", post: "pending", read: "pending"}};
          const ws = new WebSocket("ws://127.0.0.1:{self.port}/ws");
          ws.onopen = () => {{ ws.send('{{"op":"policy","name":"robot-order"}}'); window.outcome.ws = "open"; }};
          ws.onerror = () => {{ window.outcome.ws = "refused"; }};
          fetch("http://127.0.0.1:{self.port}/api/command", {{method: "POST", mode: "no-cors",
                credentials: "include", headers: {{"Content-Type": "text/plain"}},
                body: '{{"op":"policy","name":"robot-order"}}'}})
            .then(() => {{ window.outcome.post = "sent"; }}, () => {{ window.outcome.post = "failed"; }});
          fetch("http://127.0.0.1:{self.port}/api/snapshot", {{credentials: "include"}})
            .then((r) => r.text()).then((t) => {{ window.outcome.read = t; }},
                                        () => {{ window.outcome.read = "blocked"; }});
        </script>""".encode()

        class Evil(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                self.send_response(200)
                self.send_header("Content-Type", "text/html")
                self.end_headers()
                self.wfile.write(attack)

            def log_message(self, *args):
                pass

        evil = http.server.HTTPServer(("127.0.0.1", free_port()), Evil)
        threading.Thread(target=evil.serve_forever, daemon=True).start()
        self.addCleanup(evil.server_close)
        self.addCleanup(evil.shutdown)
        before = self.fetch_snapshot()["policy"]
        attacker = browser()
        self.addCleanup(quit_browser, attacker)
        # The operator's own browser: it holds the terminal's cookie.
        attacker.get(page_address(self.url, self.tokens["cli"]))
        attacker.get(f"http://127.0.0.1:{evil.server_port}/")
        outcome = wait_for("the attack to play out", lambda: (lambda o: o if all(
            v != "pending" for v in o.values()) else None)(
                attacker.execute_script("return window.outcome")), 20, 0.2)
        self.assertEqual(outcome["ws"], "refused")
        self.assertNotIn("requests", outcome["read"])  # the browser shows the page nothing
        time.sleep(1)
        self.assertEqual(self.fetch_snapshot()["policy"], before)
        # And a page without the token is told how to come in, and shown nothing else.
        stranger = browser()
        self.addCleanup(quit_browser, stranger)
        stranger.get(self.url)
        self.assertIn("needs its access token", stranger.find_element(By.TAG_NAME, "body").text)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    BINARY, SHOTS = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=[sys.argv[0], "-v"], failfast=True)
