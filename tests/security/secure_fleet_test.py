#!/usr/bin/python3
"""A secured fleet, end to end, over loopback: `guidefleet security init` makes a keystore for the
orchestrator and two robots, r2 a ROS 2 robot; `guidefleet run --security` runs a small
experiment (r1 simulated, r2 driven over ROS 2 topics with a hardware twin standing in for it,
guided by the synthetic operator) whose workers and twin join with their own certificates, and
every job is done, with its requests answered. Meanwhile a packet socket on the loopback interface
reads every UDP datagram to the run's DDS ports: not one of them carries the scene in the clear
(the fleet's topics and the robot's ROS 2 set-up topic are encrypted), while the same capture of
an unsecured run does (the check can fail). The capture needs root (AF_PACKET); without it that
part is skipped and says so. And a secured twin obeys the secured emergency stop only.

usage: secure_fleet_test.py GUIDEFLEET_BINARY SOURCE_DIR
"""
import os
import socket
import sqlite3
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from dds_domain import exclusive_domain  # noqa: E402

BINARY = SOURCE = None
MARKER = b"wall_thickness"  # in every scene the orchestrator sends a robot with its job


class LoopbackCapture:
    """Every UDP datagram on lo whose destination port is DDS domain `domain`'s (RTPS: 7400 +
    250 * domain and the 250 after it), read by a packet socket until stop()."""

    def __init__(self, domain):
        self.low = 7400 + 250 * domain
        self.datagrams = []
        self.sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
        self.sock.bind(("lo", 0))
        self.sock.settimeout(0.2)
        self.running = True
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while self.running:
            try:
                frame, (_, _, kind, _, _) = self.sock.recvfrom(65535)
            except socket.timeout:
                continue
            if kind == socket.PACKET_OUTGOING:
                continue  # each datagram on lo is seen twice: keep the incoming copy
            ip = frame[14:]
            if len(ip) < 28 or ip[0] >> 4 != 4 or ip[9] != 17:  # IPv4, UDP
                continue
            header = (ip[0] & 0x0F) * 4
            port = struct.unpack(">H", ip[header + 2:header + 4])[0]
            if self.low <= port < self.low + 250:
                self.datagrams.append(ip[header + 8:])

    def stop(self):
        self.running = False
        self.thread.join(timeout=5)
        self.sock.close()
        return self.datagrams


def can_capture():
    try:
        socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003)).close()
        return True
    except (PermissionError, OSError):
        return False


class SecureFleetTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def experiment(self, robots, guidance, time_limit_s, ros_robot=None):
        path = os.path.join(self.dir, f"secured-{robots}.toml")
        twin = (f'\n[[robot]]\nid = "{ros_robot}"\nbackend = "ros2"\nnamespace = "{ros_robot}"\n'
                "twin = true\n") if ros_robot else ""
        with open(path, "w") as f:
            f.write(f"""name = "secured"
seed = 3
time_limit_s = {time_limit_s}
push_time_limit_s = 4
planner = "rrt"
budget_clock = "wall"
repetitions = 1

[operator]
kind = "synthetic"
policy = "fifo"

[[condition]]
name = "fleet"
scenes = "{os.path.join(SOURCE, 'scenes', 'quick')}"
robots = {robots}
guidance = "{guidance}"
{twin}""")
        return path

    def run_fleet(self, experiment, db, extra, capture):
        domain = exclusive_domain()
        sniffer = LoopbackCapture(domain) if capture else None
        try:
            done = subprocess.run(
                [BINARY, "run", experiment, "--db", db, "--port", "0", "--domain", str(domain)]
                + extra, capture_output=True, text=True, timeout=240, cwd=self.dir)
        finally:
            datagrams = sniffer.stop() if sniffer else None
        return done, datagrams

    def test_a_secured_fleet_runs_its_jobs_and_its_topics_are_encrypted(self):
        keystore = os.path.join(self.dir, "keystore")
        made = subprocess.run([BINARY, "security", "init", keystore, "--robots", "r1,r2",
                               "--ros-robots", "r2"], capture_output=True, text=True, timeout=60)
        self.assertEqual(made.returncode, 0, made.stderr)
        for name in ("orchestrator", "r1", "r2", "ros-r2", "estop"):
            own = os.path.join(keystore, "participants", name)
            for f in ("cert.pem", "key.pem", "permissions.p7s"):
                self.assertTrue(os.path.exists(os.path.join(own, f)), f"{name}/{f}")
            self.assertEqual(stat.S_IMODE(os.stat(os.path.join(own, "key.pem")).st_mode), 0o600)
        for f in ("identity_ca_key.pem", "permissions_ca_key.pem"):
            self.assertEqual(stat.S_IMODE(os.stat(os.path.join(keystore, f)).st_mode), 0o600)

        capture = can_capture()
        db = os.path.join(self.dir, "secured.db")
        done, datagrams = self.run_fleet(self.experiment(2, "operator", 15, ros_robot="r2"), db,
                                         ["--security", keystore], capture)
        self.assertEqual(done.returncode, 0, done.stderr[-3000:])
        self.assertIn("2 of 2 jobs done", done.stdout + done.stderr)
        with sqlite3.connect(db) as c:
            jobs = c.execute("SELECT COUNT(*) FROM jobs WHERE finished_ns IS NOT NULL").fetchone()[0]
            answers = c.execute("SELECT COUNT(*) FROM guidance_requests "
                                "WHERE delivered_ns IS NOT NULL").fetchone()[0]
        self.assertEqual(jobs, 2)
        self.assertGreater(answers, 0, "no request was answered over the secured wire")
        if not capture:
            print("\nsecured fleet: 2 of 2 jobs done; no packet capture (needs root): "
                  "encryption not checked")
            return
        self.assertGreater(len(datagrams), 0, "the capture saw none of the run's datagrams")
        plain = [d for d in datagrams if MARKER in d]
        self.assertEqual(plain, [], "a scene crossed the secured wire in the clear")

        # The control: the same capture of an unsecured run sees the scene in the clear.
        _, open_datagrams = self.run_fleet(self.experiment(1, "none", 3),
                                           os.path.join(self.dir, "open.db"), [], True)
        open_plain = [d for d in open_datagrams if MARKER in d]
        self.assertGreater(len(open_plain), 0, "the capture cannot tell plain text from cipher")
        print(f"\nsecured fleet (r2 over ROS 2, a twin): 2 of 2 jobs done, {answers} answers; "
              f"{len(datagrams)} RTPS "
              f"datagrams captured, 0 with the scene in the clear (unsecured control: "
              f"{len(open_plain)} of {len(open_datagrams)})")

    def test_a_secured_twin_obeys_the_secured_stop_only(self):
        keystore = os.path.join(self.dir, "keystore")
        made = subprocess.run([BINARY, "security", "init", keystore, "--robots", "b1",
                               "--ros-robots", "b1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(made.returncode, 0, made.stderr)
        domain = str(exclusive_domain())
        log_path = os.path.join(self.dir, "twin.log")
        with open(log_path, "w") as log:
            twin = subprocess.Popen([BINARY, "twin", "--namespace", "b1", "--scene",
                                     "builtin:paper-s1", "--domain", domain, "--security",
                                     keystore], stdout=log, stderr=subprocess.STDOUT)
        try:
            def press(*extra):
                return subprocess.run([BINARY, "estop", "--namespace", "b1", "--domain", domain,
                                       "--hold", "2"] + list(extra),
                                      capture_output=True, text=True, timeout=60)

            def halted():
                with open(log_path) as f:
                    return "emergency stop: halted" in f.read()

            unsecured = press()
            self.assertEqual(unsecured.returncode, 0, unsecured.stderr)
            self.assertIn("(0 readers now)", unsecured.stderr + unsecured.stdout)
            self.assertFalse(halted(), "an unsecured stop reached the secured twin")
            secured = press("--security", keystore)
            self.assertEqual(secured.returncode, 0, secured.stderr)
            deadline = time.time() + 10
            while not halted() and time.time() < deadline:
                time.sleep(0.1)
            self.assertTrue(halted(), "the secured stop did not halt the secured twin")
            print("\nsecured twin: an unsecured stop found 0 readers; the secured stop halted it")
        finally:
            twin.terminate()
            twin.wait(30)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    BINARY, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=[sys.argv[0], "-v"])
