"""Headless Debian Chromium for the terminal's browser test and benchmark, through chromedriver.

chromedriver is started here on 127.0.0.1 and driven with webdriver.Remote (Selenium's own
launcher polls "localhost"). chromedriver itself still reaches Chromium's DevTools as "localhost",
so a system without that name (a bare debootstrap chroot has no /etc/hosts) gets a clear error.
Everything stays on loopback.
"""
import os
import socket
import subprocess
import time

from selenium import webdriver

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """A chromedriver process and one headless Chromium session; quit() ends both."""

    def __init__(self, width=1500, height=950):
        for tool in (CHROMIUM, CHROMEDRIVER):
            if not os.path.exists(tool):
                raise RuntimeError(f"{tool} is missing: scripts/setup.sh --tests installs "
                                   "chromium and chromium-driver")
        try:
            socket.getaddrinfo("localhost", None)
        except OSError:
            # chromedriver reaches Chromium's DevTools by this name.
            raise RuntimeError("'localhost' does not resolve here, and chromedriver needs it: add "
                               "'127.0.0.1 localhost' to /etc/hosts (every installed Debian has it; "
                               "a bare debootstrap chroot does not)")
        port = free_port()
        self.driver_process = subprocess.Popen(
            [CHROMEDRIVER, f"--port={port}", "--allowed-ips=127.0.0.1"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while True:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                if time.time() > deadline or self.driver_process.poll() is not None:
                    self.driver_process.kill()
                    raise RuntimeError("chromedriver did not start")
                time.sleep(0.05)
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for arg in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    f"--window-size={width},{height}", "--no-proxy-server"]:
            options.add_argument(arg)
        try:
            self.driver = webdriver.Remote(command_executor=f"http://127.0.0.1:{port}",
                                           options=options)
        except Exception:
            self.driver_process.kill()
            raise

    def quit(self):
        try:
            self.driver.quit()
        finally:
            self.driver_process.terminate()
            try:
                self.driver_process.wait(10)
            except subprocess.TimeoutExpired:
                self.driver_process.kill()
