#!/usr/bin/python3
"""A real robot's fault in the operator terminal, in a real browser (Debian chromium, headless,
through chromedriver and Selenium): `guidefleet twin` stands in for the robot and its motion
capture, `guidefleet worker --backend ros2` drives it, `guidefleet serve` shows it. When the
motion-capture system freezes (the twin stopped with SIGSTOP), the robot's tile turns red with
"motion capture stale" and its state reads "paused"; when it comes back, the fault goes.

usage: fault_browser_test.py GUIDEFLEET_BINARY SOURCE_DIR SCREENSHOT_DIR
"""
import os
import signal
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from chromium import Browser, free_port  # noqa: E402
from dds_domain import exclusive_domain  # noqa: E402
from waiting import wait_for  # noqa: E402
from terminal_access import get_json, page_address, tokens  # noqa: E402

BINARY = SOURCE = SHOTS = None



class RobotFaultInTheBrowser(unittest.TestCase):
    def setUp(self):
        tmp = tempfile.TemporaryDirectory(prefix="gf-fault-")
        self.addCleanup(tmp.cleanup)
        domain = str(exclusive_domain())
        port = free_port()
        self.url = f"http://127.0.0.1:{port}/"
        db = os.path.join(tmp.name, "fault.db")
        scene = os.path.join(SOURCE, "scenes", "quick", "quick-1.json")
        log = open(os.path.join(tmp.name, "processes.log"), "w")
        self.addCleanup(log.close)

        def start(*args):
            p = subprocess.Popen([BINARY, *args], stdout=log, stderr=subprocess.STDOUT)
            self.addCleanup(self.stop, p)
            return p

        self.twin = start("twin", "--namespace", "f1", "--scene", scene, "--domain", domain)
        start("worker", "--robot-id", "r1", "--backend", "ros2", "--namespace", "f1",
              "--domain", domain)
        # A human operator nobody plays: the robot waits at its first request, its job open.
        token_file = os.path.join(tmp.name, "tokens.json")
        start("serve", "--robots", "1", "--workers", "external", "--operator", "human",
              "--port", str(port), "--domain", domain, "--db", db, "--token-file", token_file)
        self.token = tokens(token_file)["operator"]
        wait_for("the robot to join", lambda: len((self.snapshot() or {}).get("robots", [])) == 1)
        subprocess.run([BINARY, "submit", "--db", db, scene], check=True,
                       stdout=subprocess.DEVNULL)
        wait_for("the robot's request", lambda: self.snapshot()["requests"])
        browser = Browser()
        self.addCleanup(browser.quit)
        self.page = browser.driver
        self.page.get(page_address(self.url, self.token))

    @staticmethod
    def stop(process):
        if process.poll() is None:
            try:
                process.send_signal(signal.SIGCONT)
            except ProcessLookupError:
                pass
            process.terminate()
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()

    def snapshot(self):
        return get_json(self.url + "api/snapshot", self.token, timeout=2)

    # The tiles are redrawn as the fleet moves (up to 10 Hz): read them in one script each time,
    # never through element handles that a redraw makes stale.
    def tile(self):
        return self.page.execute_script("""
            const t = document.querySelector('#fleet .tile');
            if (!t) return null;
            const part = (c) => { const e = t.querySelector(c); return e ? e.textContent : ''; };
            return {text: t.textContent, cls: t.className, state: part('.state'),
                    fault: part('.fault')};""")

    def fault_text(self):
        t = self.tile()
        return t["fault"] if t else ""

    def test_stale_motion_capture_shows_on_the_tile_until_it_returns(self):
        wait_for("the tile", self.tile)
        self.assertEqual(self.fault_text(), "")
        self.assertIn("(ros2)", self.tile()["text"])
        self.twin.send_signal(signal.SIGSTOP)  # motion capture freezes
        text = wait_for("the fault on the tile",
                        lambda: "motion capture stale" in self.fault_text() and self.fault_text())
        self.assertIn("end_effector", text)
        tile = self.tile()
        self.assertIn("faulted", tile["cls"])
        self.assertIn("paused", tile["state"])
        os.makedirs(SHOTS, exist_ok=True)
        self.page.save_screenshot(os.path.join(SHOTS, "robot-fault.png"))
        self.twin.send_signal(signal.SIGCONT)
        wait_for("the fault to clear", lambda: self.fault_text() == "")
        self.assertNotIn("faulted", self.tile()["cls"])

if __name__ == "__main__":
    BINARY, SOURCE, SHOTS = sys.argv[1], sys.argv[2], sys.argv[3]
    unittest.main(argv=sys.argv[:1], verbosity=2)
