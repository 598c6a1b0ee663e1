#!/usr/bin/python3
"""A real `guidefleet serve` (one simulated worker, a person answering) on 127.0.0.1 under the
attacks of the security review, over real sockets, for a bounded time: no token, a wrong token, a
foreign Host (DNS rebinding), a foreign Origin on the WebSocket, a cross-site text/plain command,
a 200 KB deeply nested command, a small one nested too deep, a query value that is not plain, a
WebSocket frame that claims 16 MB, 100 connections held open, a flood of commands, and a worker
whose robot id is not UTF-8. Each must be refused with a reason
while an operator's page (a WebSocket client with the token) keeps getting its snapshots and the
robot's request is still answered; at the end `serve` is still running, stops cleanly, and the
database passes PRAGMA integrity_check with every job accounted for. Prints what was tried and
what was refused (docs/security.md).

usage: hostile_serve_test.py GUIDEFLEET_BINARY SOURCE_DIR BUS_PEER
(BUS_PEER: tests/idl/bus_peer, a bare participant that announces any robot id)
"""
import base64
import json
import os
import socket
import sqlite3
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from chromium import free_port  # noqa: E402
from dds_domain import exclusive_domain  # noqa: E402
from terminal_access import get_json, tokens  # noqa: E402
from waiting import wait_for  # noqa: E402

BINARY = SOURCE = PEER = None


def http(port, raw, timeout=5.0):
    """Sends raw bytes to 127.0.0.1:port and returns what came back (the status line first)."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(raw)
        data = b""
        try:
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                data += chunk
                if b"\r\n\r\n" in data and len(data) > 4096:
                    break
        except socket.timeout:
            pass
        return data.decode("utf-8", "replace")


def holders_of_listening_port(port):
    """The pids whose descriptors hold the TCP socket listening on 127.0.0.1:port (from /proc)."""
    inodes = set()
    with open("/proc/net/tcp") as f:
        for line in f.readlines()[1:]:
            fields = line.split()
            if fields[1] == f"0100007F:{port:04X}" and fields[3] == "0A":
                inodes.add(fields[9])
    holders = set()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            for fd in os.listdir(f"/proc/{pid}/fd"):
                link = os.readlink(f"/proc/{pid}/fd/{fd}")
                if link.startswith("socket:[") and link[8:-1] in inodes:
                    holders.add(int(pid))
        except OSError:
            pass
    return holders


def status_of(reply):
    parts = reply.split(" ", 2)
    return int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0


def request(method, target, port, headers=None, body=b""):
    lines = [f"{method} {target} HTTP/1.1", f"Host: 127.0.0.1:{port}", "Connection: close"]
    for k, v in (headers or {}).items():
        lines.append(f"{k}: {v}")
    if body:
        lines.append(f"Content-Length: {len(body)}")
    return ("\r\n".join(lines) + "\r\n\r\n").encode() + body


class WebSocket:
    """The smallest WebSocket client (RFC 6455): upgrade, read text frames, send masked frames."""

    def __init__(self, port, headers):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        key = base64.b64encode(os.urandom(16)).decode()
        lines = ["GET /ws HTTP/1.1", f"Host: 127.0.0.1:{port}", "Upgrade: websocket",
                 "Connection: Upgrade", f"Sec-WebSocket-Key: {key}", "Sec-WebSocket-Version: 13"]
        lines += [f"{k}: {v}" for k, v in headers.items()]
        self.sock.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                break
            head += chunk
        self.status = status_of(head.decode("utf-8", "replace"))

    def read(self):
        def exact(n):
            data = b""
            while len(data) < n:
                chunk = self.sock.recv(n - len(data))
                if not chunk:
                    raise ConnectionError("closed")
                data += chunk
            return data
        b0, b1 = exact(2)
        n = b1 & 0x7F
        if n == 126:
            n = struct.unpack(">H", exact(2))[0]
        elif n == 127:
            n = struct.unpack(">Q", exact(8))[0]
        payload = exact(n)
        if b0 & 0x0F == 0x8:
            raise ConnectionError("closed by the server")
        return json.loads(payload)

    def send_raw(self, data):
        self.sock.sendall(data)

    def send(self, text):
        payload = text.encode()
        mask = os.urandom(4)
        n = len(payload)
        head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else
                                bytes([0x80 | 126]) + struct.pack(">H", n))
        self.send_raw(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))

    def close(self):
        self.sock.close()


class HostileClients(unittest.TestCase):
    def test_every_attack_is_refused_and_the_fleet_goes_on(self):
        tmp = tempfile.TemporaryDirectory(prefix="gf-hostile-")
        self.addCleanup(tmp.cleanup)
        port = free_port()
        domain = str(exclusive_domain())
        db = os.path.join(tmp.name, "hostile.db")
        token_file = os.path.join(tmp.name, "tokens.json")
        log = open(os.path.join(tmp.name, "serve.log"), "w")
        serve = subprocess.Popen([BINARY, "serve", "--robots", "1", "--operator", "human",
                                  "--port", str(port), "--domain", domain, "--db", db,
                                  "--token-file", token_file],
                                 stdout=log, stderr=subprocess.STDOUT)

        def stop():
            if serve.poll() is None:
                serve.kill()
            log.close()
        self.addCleanup(stop)
        token = tokens(token_file)["operator"]
        base = f"http://127.0.0.1:{port}/"
        snapshot = lambda: get_json(base + "api/snapshot", token)  # noqa: E731
        wait_for("the worker", lambda: len((snapshot() or {}).get("robots", [])) == 1, 60)
        # The worker serve started inherits none of its descriptors: only serve holds its port.
        self.assertEqual(holders_of_listening_port(port), {serve.pid})
        scene = os.path.join(SOURCE, "scenes", "quick", "quick-1.json")
        subprocess.run([BINARY, "submit", "--db", db, scene, "--time-limit", "120"], check=True,
                       stdout=subprocess.DEVNULL)
        page = WebSocket(port, {"Authorization": f"Bearer {token}"})
        self.assertEqual(page.status, 101)
        self.assertEqual(page.read()["type"], "hello")
        # The operator's page is read all along: when each snapshot came, and the latest.
        frames = []  # (time, message)

        def read_page():
            try:
                while True:
                    frames.append((time.time(), page.read()))
            except (ConnectionError, OSError, ValueError):
                pass
        reader = threading.Thread(target=read_page, daemon=True)
        reader.start()
        tried = {}  # attack -> (what came back, whether that is the refusal expected)

        def attack(name, expected, reply):
            got = status_of(reply) if isinstance(reply, str) else reply
            tried[name] = (got, got in expected)

        policy = b'{"op":"policy","name":"robot-order"}'
        attack("no token", {401}, http(port, request("GET", "/api/snapshot", port)))
        attack("wrong token", {401}, http(port, request(
            "GET", "/api/snapshot", port, {"Authorization": "Bearer " + "0" * 32})))
        attack("foreign Host (DNS rebinding)", {403}, http(port, request(
            "GET", "/api/snapshot", port, {"Authorization": f"Bearer {token}"}).replace(
                f"Host: 127.0.0.1:{port}".encode(), b"Host: attacker.example")))
        evil = WebSocket(port, {"Authorization": f"Bearer {token}",
                                "Origin": "https://evil.example"})
        attack("foreign Origin WebSocket", {403}, evil.status)
        evil.close()
        attack("cross-site text/plain command", {403, 415}, http(port, request(
            "POST", "/api/command", port, {"Authorization": f"Bearer {token}",
                                           "Origin": "https://evil.example",
                                           "Content-Type": "text/plain"}, policy)))
        deep = b'{"op":"claim","seq":' + b"[" * 100000 + b"]" * 100000 + b"}"
        attack("200 KB nested command", {413}, http(port, request(
            "POST", "/api/command", port, {"Authorization": f"Bearer {token}",
                                           "Content-Type": "application/json"}, deep)))
        nested = b'{"op":"claim","request_id":"x","seq":' + b"[" * 40 + b"]" * 40 + b"}"
        too_deep = http(port, request("POST", "/api/command", port,
                                      {"Authorization": f"Bearer {token}",
                                       "Content-Type": "application/json"}, nested))
        attack("small command nested 40 deep", {True},
               status_of(too_deep) == 409 and "nests at most" in too_deep)
        attack("query value that is not plain", {400}, http(port, request(
            "GET", "/api/snapshot?robot=r1%20or%201", port, {"Authorization": f"Bearer {token}"})))
        big = WebSocket(port, {"Authorization": f"Bearer {token}"})
        big.read()
        # A frame that claims 16 MB: the server must close this page, not buffer it.
        big.send_raw(bytes([0x81, 0x80 | 127]) + struct.pack(">Q", 16 << 20) + os.urandom(4) +
                     b"x" * 1024)
        closed = False
        try:
            for _ in range(50):
                big.read()
        except (ConnectionError, OSError):
            closed = True
        attack("16 MB WebSocket frame", {True}, closed)
        big.close()
        held = []
        for _ in range(100):
            try:
                held.append(socket.create_connection(("127.0.0.1", port), timeout=5))
            except OSError:
                break
        busy = http(port, request("GET", "/api/snapshot", port,
                                  {"Authorization": f"Bearer {token}"}))
        attack("100 connections held open", {503}, busy)
        for s in held:
            s.close()
        wait_for("the connection places to come back", lambda: snapshot() is not None, 20, 0.2)
        flood = WebSocket(port, {"Authorization": f"Bearer {token}"})
        flood.read()
        for i in range(300):
            flood.send('{"op":"policy","name":"fifo","seq":%d}' % i)
        refused_flood = 0
        deadline = time.time() + 10
        while time.time() < deadline and refused_flood == 0:
            m = flood.read()
            if m.get("type") == "result" and "too many commands" in m.get("error", ""):
                refused_flood += 1
        attack("flood of 300 commands", {True}, refused_flood > 0)
        flood.close()
        attacks_ended = time.time()
        # guidefleet's own worker refuses such an id; a hostile participant sends it anyway.
        own = subprocess.run(
            [BINARY.encode(), b"worker", b"--robot-id", b"r\xff", b"--domain", domain.encode()],
            capture_output=True, timeout=30)
        self.assertEqual(own.returncode, 1)
        self.assertIn(b"cannot be a robot id", own.stderr)
        bad_worker = subprocess.Popen(
            [PEER.encode(), b"r9", domain.encode(), b"--claim", b"r\xff"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(3)
        bad_worker.terminate()
        bad_worker.wait(10)
        attack("worker with a non-UTF-8 robot id", {True},
               serve.poll() is None and len(snapshot()["robots"]) == 1)

        # Every attack was refused as expected.
        wrong = {name: got for name, (got, refused) in tried.items() if not refused}
        self.assertEqual(wrong, {}, "attacks not refused as expected")
        # The operator's page kept getting snapshots while it went on; the robot's request is
        # answered.
        during = [t for t, m in frames if m.get("type") == "snapshot" and t <= attacks_ended]
        self.assertTrue(during, "the operator's page got no snapshot during the attacks")
        seen = wait_for("the page's snapshot with the robot's request", lambda: next(
            (m for _, m in reversed(frames) if m.get("type") == "snapshot" and m["requests"]),
            None), 120, 0.2)
        request_id = seen["requests"][0]["request_id"]
        answered = subprocess.run([BINARY, "answer", request_id, "--reach", "--port", str(port),
                                   "--token-file", token_file], capture_output=True, text=True)
        self.assertEqual(answered.returncode, 0, answered.stderr)
        page.close()
        wait_for("the job to end", lambda: sqlite3.connect(db).execute(
            "SELECT COUNT(*) FROM jobs WHERE status IN ('done', 'interrupted')").fetchone()[0] == 1,
            180, 0.5)
        self.assertIsNone(serve.poll(), "serve died")
        serve.terminate()
        self.assertEqual(serve.wait(60), 0)
        con = sqlite3.connect(db)
        self.assertEqual(con.execute("PRAGMA integrity_check").fetchone()[0], "ok")
        statuses = [r[0] for r in con.execute("SELECT status FROM jobs")]
        self.assertEqual(statuses, ["done"])
        with open(os.path.join(tmp.name, "serve.log"), "rb") as f:
            out = f.read()
        self.assertNotIn(b"\xff", out, "an invalid byte reached the log")
        out = out.decode()
        summary = [line for line in out.splitlines() if "refused" in line and "requests (" in line]
        wire = [line for line in out.splitlines() if line.startswith("the wire: refused")]
        self.assertTrue(wire and "malformed" in wire[-1], "the worker with a bad id went unseen")
        refused = sum(1 for _, ok in tried.values() if ok)
        print(f"\n{len(tried)} attacks tried, {refused} refused, 0 crashes; the page got "
              f"{len(during)} snapshots during them; serve says: "
              f"{summary[-1] if summary else '(no summary)'}; {wire[-1]}")
        for name, (got, _) in tried.items():
            print(f"  {name}: {got}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    BINARY, SOURCE, PEER = (os.path.abspath(a) for a in sys.argv[1:4])
    unittest.main(argv=[sys.argv[0], "-v"])
