"""Starts `hybridcat serve` on the loopback address and a free port for a test."""

import json
import os
import signal
import subprocess
import urllib.request

HYBRIDCAT = os.environ.get("HYBRIDCAT", "hybridcat")


class Serve:
    def __init__(self, kb, *extra, port=0):
        self.kb = kb
        self.extra = list(extra)
        self.port = port
        self.process = None
        self.url = None

    def start(self):
        self.process = subprocess.Popen(
            [HYBRIDCAT, "serve", "--kb", self.kb, "--port", str(self.port), *self.extra],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = self.process.stdout.readline()
        if not line.startswith("serving "):
            raise RuntimeError(f"hybridcat serve did not start: {line!r}")
        self.url = line.split(" at ")[1].strip()
        return self

    def kill(self, sig=signal.SIGKILL):
        if self.process and self.process.poll() is None:
            self.process.send_signal(sig)
            self.process.wait(timeout=30)
        if self.process and self.process.stdout:
            self.process.stdout.close()

    def call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.url.rstrip("/") + path, data=data, method=method)
        if data is not None:
            request.add_header("Content-Type", "application/json")
        with urllib.request.urlopen(request, timeout=30) as response:
            return json.load(response)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.kill(signal.SIGTERM)
