#!/usr/bin/python3
"""The operator terminal at a thousand robots, in a real headless Chromium: the real terminal
server (large_fleet_terminal) over a fake fleet of 1000 robots - two faulted, three lost, 290
waiting - and a queue of 300 requests that moves every 50 ms.

usage: large_fleet_browser_test.py LARGE_FLEET_TERMINAL SCREENSHOT_DIR

Checks: the fleet panel sums the fleet up (counts by state, faults first) and draws tiles only
for the robots on screen, faulted first; its filters (waiting, faulted, lost, a robot id) list
what they say; scrolling to the end of the list draws the robots there; the queue shows its
counts and its head, not 300 rows; every snapshot the page receives is bounded in size, and they
come at a bounded rate; a new request anywhere in the queue reaches the page (its arrivals). It
reports the sizes and rates it saw; it asserts bounds, never speed.
"""
import json
import os
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from chromium import Browser  # noqa: E402
from terminal_access import page_address  # noqa: E402
from waiting import wait_for  # noqa: E402

SERVER = None
SHOTS = None
MAX_FRAME_BYTES = 256 * 1024  # a snapshot is never larger, whatever the fleet's size
MAX_FRAMES_PER_S = 60          # queue frames at most 40 a second, plus the page's own views


class LargeFleetInTheBrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = subprocess.Popen([SERVER, "--seconds", "240"], stdin=subprocess.PIPE,
                                      stdout=subprocess.PIPE, text=True)
        hello = json.loads(cls.server.stdout.readline())
        cls.browser = Browser()
        cls.page = cls.browser.driver
        # A page that watches: it claims nothing, so the fake fleet's operator answers the head.
        cls.page.get(page_address(hello["url"], hello["watcher"], watch=1))
        wait_for("the page to connect", lambda: cls.js(
            "return document.getElementById('connection').textContent") == "connected", 30)
        # Count what reaches the page from here on.
        cls.js("""
          window.__frames = [];
          const socket = state.socket, handle = socket.onmessage;
          socket.onmessage = (e) => {
            window.__frames.push([performance.now(), e.data.length]);
            handle(e);
          };""")

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()
        cls.server.stdin.close()
        cls.server.wait(timeout=30)

    @classmethod
    def js(cls, script, *args):
        return cls.page.execute_script(script, *args)

    def tiles(self):
        return self.js("return [...document.querySelectorAll('#fleet .tile')].map("
                       "(t) => [t.dataset.robot, t.className]);")

    def text(self, element_id):
        return self.js(f"return document.getElementById('{element_id}').textContent;")

    def shot(self, name):
        os.makedirs(SHOTS, exist_ok=True)
        self.page.save_screenshot(os.path.join(SHOTS, name + ".png"))

    def show(self, which):
        self.js(f"document.querySelector('#fleet-filters button[data-show=\"{which}\"]').click();")

    def filter_robot(self, text):
        self.js("const i = document.getElementById('robot-filter'); i.value = arguments[0];"
                "i.dispatchEvent(new Event('input'));", text)

    def test_1_the_fleet_is_summed_up_and_only_the_robots_on_screen_are_drawn(self):
        wait_for("the fleet's summary", lambda: self.text("fleet-count") == "(1000)", 30)
        summary = self.text("fleet-summary")
        self.assertTrue(summary.startswith("2 faulted · 3 lost · 290 waiting"), summary)
        self.assertIn("planning", summary)
        tiles = wait_for("tiles", self.tiles, 10)
        self.assertLess(len(tiles), 40, "tiles only for what is on screen")
        self.assertGreaterEqual(len(tiles), 4)
        self.assertEqual([t[0] for t in tiles[:2]], ["r7", "r500"], "faults first")
        self.assertIn("faulted", tiles[0][1])
        self.assertEqual([t[0] for t in tiles[2:5]], ["r3", "r4", "r5"], "then the lost")
        self.assertIn("lost", tiles[2][1])
        self.assertIn("of 1000 robots", self.text("fleet-range"))
        self.shot("large-fleet")

    def test_2_filters_list_what_they_say(self):
        self.show("waiting")
        wait_for("290 waiting", lambda: "of 290 waiting" in self.text("fleet-range"), 10)
        wait_for("waiting tiles only", lambda: self.tiles() and all(
            "asking" in c for _, c in self.tiles()), 10)
        self.show("faulted")
        wait_for("the two faulted", lambda: [t[0] for t in self.tiles()] == ["r7", "r500"], 10)
        self.show("lost")
        wait_for("the three lost", lambda: [t[0] for t in self.tiles()] == ["r3", "r4", "r5"], 10)
        self.show("all")
        self.filter_robot("r99")
        wait_for("r99 and r990-r999", lambda: "of 11 robots matching" in self.text("fleet-range"),
                 10)
        expected = ["r99"] + [f"r{k}" for k in range(990, 1000)]  # as many as fit on screen
        wait_for("their tiles", lambda: self.tiles() and [t[0] for t in self.tiles()] ==
                 expected[:len(self.tiles())], 10)
        self.shot("large-fleet-filtered")
        self.filter_robot("")
        wait_for("all of them again", lambda: "of 1000 robots" in self.text("fleet-range"), 10)

    def test_3_scrolling_draws_the_robots_scrolled_to(self):
        self.js("const l = document.getElementById('fleet-list'); l.scrollTop = l.scrollHeight;")
        # The rest come after the faulted, lost and waiting ones, in natural order: r1000 last.
        wait_for("the last robots", lambda: "r1000" in [t[0] for t in self.tiles()], 10)
        self.assertLess(len(self.tiles()), 40)
        self.assertIn("of 1000 robots", self.text("fleet-range"))
        self.js("document.getElementById('fleet-list').scrollTop = 0;")
        wait_for("the top again", lambda: self.tiles() and self.tiles()[0][0] == "r7", 10)

    def test_4_the_queue_shows_its_counts_and_its_head(self):
        # The queue moves every 50 ms (one answered, then one more arrives): a frame drawn between
        # the two shows 299.
        self.assertIn(self.text("queue-count"), ("(299)", "(300)"))
        self.assertIn("waiting for an operator", self.text("queue-summary"))
        rows = self.js("return document.querySelectorAll('#queue li[data-id]').length;")
        self.assertLessEqual(rows, 16)
        self.assertGreater(rows, 0)
        more = self.js("return [...document.querySelectorAll('#queue li.more')].map("
                       "(li) => li.textContent);")
        self.assertTrue(any("more waiting" in m for m in more), more)

    def test_5_snapshots_are_bounded_in_size_and_rate_and_carry_every_arrival(self):
        self.js("window.__frames = [];")
        time.sleep(5)
        frames = self.js("return window.__frames;")
        sizes = [n for _, n in frames]
        span_s = (frames[-1][0] - frames[0][0]) / 1000 if len(frames) > 1 else 0
        rate = len(frames) / span_s if span_s else 0
        print(f"\n    frames in 5 s: {len(frames)} ({rate:.1f}/s); bytes: max {max(sizes)}, "
              f"median {sorted(sizes)[len(sizes) // 2]}", file=sys.stderr)
        self.assertGreater(len(frames), 10, "the moving queue reaches the page")
        self.assertLess(max(sizes), MAX_FRAME_BYTES)
        self.assertLess(rate, MAX_FRAMES_PER_S)
        # A request arrives every 50 ms at the back of the queue (far from its head): the page
        # hears of each.
        shown = self.js("return window.guidefleet.arrivals();")
        newest = max(int(k[1:]) for k in shown)
        recent = [f"q{n}" for n in range(newest - 60, newest)]
        missing = [q for q in recent if q not in shown]
        self.assertEqual(missing, [], "arrivals the page never showed")


if __name__ == "__main__":
    SERVER, SHOTS = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1], verbosity=2)
