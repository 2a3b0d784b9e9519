"""Starts `heed serve` for a test and talks to it over real HTTP on loopback.

Every wait has a real deadline (DEADLINE seconds, generous for a loaded machine under a
sanitizer) and waits for a condition, never for a fixed time. The server is started with
--port 0: it picks a free port and prints it, so that tests never collide.
"""
import http.client
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

DEADLINE = 90.0


class Server:
    """One `heed serve` process; its standard output is read on a thread (the log lines)."""

    def __init__(self, heed, *args, env=None):
        e = dict(os.environ)
        e.update(env or {})
        self.proc = subprocess.Popen([heed, "serve", "--port", "0", *args], stdin=subprocess.DEVNULL,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=e)
        self.lines = []
        self.err = []
        self.cond = threading.Condition()
        self.readers = [threading.Thread(target=self._read, args=(self.proc.stdout, self.lines), daemon=True),
                        threading.Thread(target=self._read, args=(self.proc.stderr, self.err), daemon=True)]
        for t in self.readers:
            t.start()
        line = self.wait_line(r"^open (http://\S+) in a browser")
        self.url = re.search(r"(http://\S+)", line).group(1)
        m = re.match(r"http://([^/]+):(\d+)/(\?token=(\w+))?", self.url)
        self.host, self.port = m.group(1), int(m.group(2))
        self.link = m.group(4)  # the one-time link's token (one browser)
        self.token = None       # the access token for scripts (Authorization: Bearer)
        if self.link:
            self.token = re.search(r"Authorization: Bearer (\w+)", self.wait_line(r"Authorization: Bearer \w+")).group(1)
        self.base = f"http://{self.host}:{self.port}/"

    def _read(self, stream, into):
        for raw in stream:
            with self.cond:
                into.append(raw.decode("utf-8", "replace").rstrip("\n"))
                self.cond.notify_all()
        with self.cond:
            into.append(None)  # end of file
            self.cond.notify_all()

    def wait_line(self, pattern, start=0):
        """The first output line from `start` on matching `pattern` (fails at end of file or deadline)."""
        rx = re.compile(pattern)
        end = time.monotonic() + DEADLINE
        with self.cond:
            i = start
            while True:
                while i < len(self.lines):
                    if self.lines[i] is None:
                        fail(f"heed serve ended before printing /{pattern}/; stderr: {self.stderr()}")
                    if rx.search(self.lines[i]):
                        return self.lines[i]
                    i += 1
                left = end - time.monotonic()
                if left <= 0:
                    fail(f"heed serve printed no line matching /{pattern}/ within {DEADLINE} s")
                self.cond.wait(left)

    def stderr(self):
        with self.cond:
            return "\n".join(l for l in self.err if l is not None)

    def connection(self):
        return http.client.HTTPConnection("127.0.0.1", self.port, timeout=DEADLINE)

    def request(self, method, path, body=None, headers=None, conn=None):
        """(status, headers as a dict with lower-case names, body bytes). A new connection unless given one."""
        own = conn is None
        c = conn or self.connection()
        h = {"Host": f"127.0.0.1:{self.port}"}
        if self.token:
            h["Authorization"] = f"Bearer {self.token}"
        h.update(headers or {})
        for k in [k for k, v in h.items() if v is None]:
            del h[k]
        if isinstance(body, (dict, list)):
            body = json.dumps(body).encode()
            h.setdefault("Content-Type", "application/json")
        c.request(method, path, body=body, headers=h)
        r = c.getresponse()
        data = r.read()
        out = (r.status, {k.lower(): v for k, v in r.getheaders()}, data)
        if own:
            c.close()
        return out

    def line(self, text, conn=None, expect=200):
        status, _, body = self.request("POST", "/api/line", {"line": text}, conn=conn)
        if status != expect:
            fail(f"POST {text!r}: status {status}, expected {expect}: {body[:300]!r}")
        return json.loads(body)

    def state(self, conn=None):
        status, _, body = self.request("GET", "/api/state", conn=conn)
        if status != 200:
            fail(f"GET /api/state: {status} {body[:200]!r}")
        return json.loads(body)

    def state_when(self, condition, what):
        """The state once `condition(state)` holds (the trainer publishes its first plan a moment
        after the server starts, later on a loaded machine); fails after DEADLINE seconds."""
        end = time.monotonic() + DEADLINE
        while True:
            st = self.state()
            if condition(st):
                return st
            if time.monotonic() > end:
                fail(f"{what}: not within {DEADLINE} s; the last state: {json.dumps(st)[:300]}")
            time.sleep(0.05)

    def stop(self):
        """SIGTERM, then the exit status within the deadline (0 expected: a clean stop)."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            rc = self.proc.wait(timeout=DEADLINE)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            fail(f"heed serve did not stop within {DEADLINE} s of SIGTERM")
        for t in self.readers:
            t.join(DEADLINE)
        if rc != 0:
            fail(f"heed serve exited with {rc}; stderr:\n{self.stderr()}")
        return rc

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def fail(message):
    print(f"FAILED: {message}", file=sys.stderr, flush=True)
    raise SystemExit(1)


def check(condition, message):
    if not condition:
        fail(message)


def run(main):
    """Runs main(heed) with the binary from argv[1]; prints PASSED or the failure."""
    heed = os.path.abspath(sys.argv[1])
    started = time.monotonic()
    main(heed, sys.argv[2:])
    print(f"PASSED in {time.monotonic() - started:.1f} s", flush=True)
