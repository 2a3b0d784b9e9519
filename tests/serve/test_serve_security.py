#!/usr/bin/env python3
"""heed serve's rules for requests, over real HTTP on loopback (docs/web.md, "Security").

Usage: test_serve_security.py HEED
Every refused request gets a 4xx with a JSON message that says why, and changes nothing:
the advice list is compared before and after. Also: the strict Content-Security-Policy, the
access token (asked for on a non-loopback address, or with --require-token), the rate limit,
the commands a page may not give, and one log line per request.
"""
import json
import os
import re
import socket
import subprocess
import tempfile

from harness import Server, check, fail, run


def error_of(status, body, expected, what):
    check(status == expected, f"{what}: status {status}, expected {expected}: {body[:200]!r}")
    try:
        message = json.loads(body)["error"]
    except (ValueError, KeyError, TypeError):
        fail(f"{what}: the body is not a JSON error: {body[:200]!r}")
    check(isinstance(message, str) and len(message) > 10, f"{what}: no clear message: {message!r}")
    return message


def advice(server):
    return server.state()["knowledge"]["advice"]


def loopback_server(heed, workdir):
    s = Server(heed, "--seed", "3")
    try:
        # The page, its script and style sheet; a CSP that allows no inline script.
        status, h, body = s.request("GET", "/")
        check(status == 200 and h["content-type"].startswith("text/html"), f"GET /: {status} {h}")
        csp = h.get("content-security-policy", "")
        for rule in ("default-src 'none'", "script-src 'self'", "style-src 'self'", "frame-ancestors 'none'"):
            check(rule in csp, f"the Content-Security-Policy lacks {rule}: {csp}")
        check("unsafe" not in csp, f"the Content-Security-Policy allows something unsafe: {csp}")
        check(h.get("x-content-type-options") == "nosniff", "no X-Content-Type-Options: nosniff")
        page = body.decode()
        scripts = re.findall(r"<script[^>]*>", page)
        check(scripts and all("src=" in t for t in scripts), f"the page has an inline script: {scripts}")
        check("http://" not in page.replace("http://www.w3.org", "") and "https://" not in page,
              "the page refers to another site")
        for path, kind in (("/app.js", "text/javascript"), ("/app.css", "text/css"), ("/favicon.svg", "image/svg+xml")):
            status, h, _ = s.request("GET", path)
            check(status == 200 and h["content-type"].startswith(kind), f"GET {path}: {status} {h.get('content-type')}")

        st = s.state()
        check(st["assembly"]["name"] == "cranfield" and len(st["assembly"]["parts"]) == 9, "the state names the assembly")
        check(st["knowledge"]["advice"] == [], "a fresh session has no advice")
        r = s.line("Start with one yellow block")
        check(r["ok"] and r["advice_id"] == 1 and "understood" in r, f"the first advice: {r}")
        before = advice(s)
        check(len(before) == 1, f"one piece of advice: {before}")

        good = {"line": "End with a yellow block"}
        refusals = [
            ("a foreign Host", "GET", "/api/state", None, {"Host": "evil.example"}, 403),
            ("a foreign Host on a POST", "POST", "/api/line", good, {"Host": "evil.example:%d" % s.port}, 403),
            ("a Host with another port", "GET", "/api/state", None, {"Host": "127.0.0.1:1"}, 403),
            ("a foreign Origin", "POST", "/api/line", good, {"Origin": "http://evil.example"}, 403),
            ("another port's Origin", "POST", "/api/line", good, {"Origin": "http://127.0.0.1:1"}, 403),
            ("the null Origin", "POST", "/api/line", good, {"Origin": "null"}, 403),
            ("a cross-site fetch", "GET", "/api/state", None, {"Sec-Fetch-Site": "cross-site"}, 403),
            ("a form post", "POST", "/api/line", b"line=End+with+a+yellow+block",
             {"Content-Type": "application/x-www-form-urlencoded"}, 415),
            ("a body that is not JSON", "POST", "/api/line", b"{\"line\": ", {"Content-Type": "application/json"}, 400),
            ("JSON without the line", "POST", "/api/line", {"sentence": "End with a yellow block"}, None, 400),
            ("JSON with more than the line", "POST", "/api/line", {"line": "End with a yellow block", "x": 1}, None, 400),
            ("a line that is not a string", "POST", "/api/line", {"line": 7}, None, 400),
            ("a line with a line break", "POST", "/api/line", {"line": "End with a yellow block\n:reset"}, None, 400),
            ("a line too long", "POST", "/api/line", {"line": "the shaft before the lever " * 40}, None, 413),
            ("a body too large", "POST", "/api/line", json.dumps({"line": "x" * 20000}).encode(),
             {"Content-Type": "application/json"}, 413),
            (":save from a page", "POST", "/api/line", {"line": ":save " + os.path.join(workdir, "copy.heed")}, None, 403),
            (":load from a page", "POST", "/api/line", {"line": ":load /etc/passwd"}, None, 403),
            (":graph FILE from a page", "POST", "/api/line", {"line": ":graph " + os.path.join(workdir, "g.svg")}, None, 403),
            (":quit from a page", "POST", "/api/line", {"line": ":q"}, None, 403),
            ("a path outside the page", "GET", "/../../etc/passwd", None, None, 404),
            ("a file of the source tree", "GET", "/src/serve/web/app.js", None, None, 404),
            ("an unknown API", "GET", "/api/secrets", None, None, 404),
            ("PUT", "PUT", "/api/line", good, None, 405),
            ("DELETE", "DELETE", "/api/state", None, None, 405),
        ]
        for what, method, path, body, headers, expected in refusals:
            status, _, data = s.request(method, path, body, headers)
            error_of(status, data, expected, what)
            check(advice(s) == before, f"{what} changed the advice")
        check(not os.path.exists(os.path.join(workdir, "copy.heed")), ":save wrote a file")
        check(not os.path.exists(os.path.join(workdir, "g.svg")), ":graph wrote a file")

        # A chunked body (no Content-Length) is refused before it is read.
        c = s.connection()
        c.putrequest("POST", "/api/line", skip_host=True)
        c.putheader("Host", f"127.0.0.1:{s.port}")
        c.putheader("Content-Type", "application/json")
        c.putheader("Transfer-Encoding", "chunked")
        c.endheaders()
        payload = json.dumps(good).encode()
        c.send(b"%x\r\n%s\r\n0\r\n\r\n" % (len(payload), payload))
        r = c.getresponse()
        error_of(r.status, r.read(), 411, "a chunked body")
        c.close()
        # Not HTTP at all.
        with socket.create_connection(("127.0.0.1", s.port), timeout=60) as raw:
            raw.sendall(b"HELLO THERE\r\n\r\n")
            reply = raw.recv(4096)
            check(reply.startswith(b"HTTP/1.1 400"), f"garbage: {reply[:80]!r}")
        check(advice(s) == before, "the refused requests changed the advice")

        # Words that are not understood, and a contradiction: answered (200), failed, nothing taken.
        r = s.line("Put the flux capacitor on top")
        check(r["ok"] is False and r["error"] and r["column"] >= 1, f"not understood: {r}")
        r = s.line("Start with the shaft")
        check(r["ok"] is False and "error" in r, f"a contradiction: {r}")
        check(advice(s) == before, "a failed line changed the advice")
        r = s.line("End with a yellow block")
        check(r["ok"] and r["advice_id"] == 2, f"good advice after the refusals: {r}")

        # The port is taken: a second server says so (exit status 1).
        p = subprocess.run([heed, "serve", "--port", str(s.port)], capture_output=True, text=True, timeout=90)
        check(p.returncode == 1 and "cannot listen" in p.stderr, f"a taken port: {p.returncode} {p.stderr!r}")

        # One log line per request, with the sentence of a line.
        s.wait_line(r' POST /api/line 200 "End with a yellow block"')
        s.wait_line(r" GET /api/secrets 404")
    finally:
        s.stop()


def token_server(heed, *args):
    s = Server(heed, *args)
    try:
        check(s.token is not None and re.fullmatch(r"[0-9a-f]{48}", s.token), f"no access token printed: {s.url}")
        check(s.link is not None and re.fullmatch(r"[0-9a-f]{48}", s.link) and s.link != s.token,
              f"no one-time link of its own printed: {s.url}")
        token = s.token
        none = {"Authorization": None}
        for path in ("/", "/app.js", "/api/state", "/api/events", "/api/graph.svg"):
            status, _, body = s.request("GET", path, headers=none)
            error_of(status, body, 401, f"GET {path} without the token")
        status, _, body = s.request("GET", "/?token=" + "0" * 48, headers=none)
        error_of(status, body, 401, "a wrong token")
        status, _, body = s.request("GET", "/?token=" + token, headers=none)
        error_of(status, body, 401, "the scripts' token in a link")
        status, _, body = s.request("GET", "/api/state", headers={"Authorization": "Bearer " + token[:-1] + "x"})
        error_of(status, body, 401, "a wrong bearer token")
        status, _, body = s.request("GET", "/api/state", headers={"Authorization": "Bearer " + s.link})
        error_of(status, body, 401, "the link's token as a bearer token")
        status, _, body = s.request("POST", "/api/line", {"line": "Start with one yellow block"}, headers=none)
        error_of(status, body, 401, "a line without the token")
        # The printed link: exchanged once for this browser's session value, in a cookie of
        # this server's own; the link is then used up, and the server prints a fresh one.
        status, h, _ = s.request("GET", "/?token=" + s.link, headers=none)
        check(status == 303 and h.get("location") == "/", f"the printed address: {status} {h}")
        cookie = h.get("set-cookie", "")
        m = re.match(r"heed_session_%d_[0-9a-f]{8}=([0-9a-f]{48});" % s.port, cookie)
        check(m is not None and m.group(1) not in (token, s.link), f"the cookie's name and value: {cookie}")
        for attribute in ("Path=/", "HttpOnly", "SameSite=Strict", "Max-Age=28800"):
            check(attribute in cookie.split("; "), f"the cookie lacks {attribute}: {cookie}")
        jar = {"Authorization": None, "Cookie": cookie.split(";")[0]}
        status, _, _ = s.request("GET", "/", headers=jar)
        check(status == 200, f"the page with the cookie: {status}")
        status, _, _ = s.request("GET", "/api/state", headers=jar)
        check(status == 200, f"the state with the cookie: {status}")
        status, _, body = s.request("GET", "/?token=" + s.link, headers=none)
        error_of(status, body, 401, "the link used a second time")
        fresh = s.wait_line(r"the one-time link was used by 127\.0\.0\.1; for another browser open http://\S+\?token=[0-9a-f]{48}$")
        link2 = fresh.rsplit("=", 1)[1]
        check(link2 != s.link, "the fresh link is the old one")
        status, h, _ = s.request("GET", "/?token=" + link2, headers=none)
        cookie2 = h.get("set-cookie", "")
        check(status == 303 and cookie2.split("=")[0] == cookie.split("=")[0] and cookie2 != cookie,
              f"the second browser's link: {status} {cookie2}")
        status, _, _ = s.request("GET", "/api/state", headers={"Authorization": None, "Cookie": cookie2.split(";")[0]})
        check(status == 200, f"the second browser's cookie: {status}")
        status, _, _ = s.request("GET", "/api/state", headers=jar)
        check(status == 200, f"the first browser's cookie after the second came in: {status}")
        check(s.state()["knowledge"]["advice"] == [], "the refused line was taken")
        r = s.line("Start with one yellow block")
        check(r["ok"], f"a line with the token: {r}")
    finally:
        s.stop()


def rate_server(heed):
    s = Server(heed, "--rate", "0.01")  # a burst of 10, then one request per 100 s
    try:
        c = s.connection()
        statuses = []
        for _ in range(14):
            status, h, body = s.request("GET", "/api/state", conn=c)
            statuses.append(status)
            if status == 429:
                error_of(status, body, 429, "too many requests")
                check(int(h.get("retry-after", "0")) >= 1, f"no Retry-After: {h}")
                c.close()
                c = s.connection()  # the refusal closed the connection
        c.close()
        check(statuses[:10] == [200] * 10, f"the burst: {statuses}")
        check(statuses[10:] == [429] * 4, f"after the burst: {statuses}")
    finally:
        s.stop()


def main(heed, args):
    with tempfile.TemporaryDirectory() as workdir:
        os.chdir(workdir)
        loopback_server(heed, workdir)
        token_server(heed, "--require-token")
        token_server(heed, "--host", "0.0.0.0")
        rate_server(heed)


if __name__ == "__main__":
    run(main)
