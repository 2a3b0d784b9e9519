#!/usr/bin/env python3
"""heed serve's page in a real browser: Debian's chromium, headless, driven by selenium.

Usage: test_serve_browser.py HEED --screenshots DIR [--pace N] [--method M]
Loads the page, gives the paper's participant 2 dialogue and checks each answer, the plan
tiles, the advice list and the graph; a contradiction shows the error with the offending
words marked and changes nothing; the input line's history; undo; a second tab shows the
same state and its forget reaches the first tab live; a reload shows the current state; the
footer shows the version and commit of heed --version; the Ask button puts a question and
"either way" answers it, the parts dragged into an order are a demonstration, the
question's answer buttons answer it, and an order too long for one line is not sent (issue 23).
Writes web-start.png, web-error.png, web-participant2.png and web-demonstration.png (1280x800) into DIR.
Every wait waits for a condition, with a deadline (harness.DEADLINE).
"""
import json
import os
import shutil
import struct
import subprocess
import tempfile

from harness import DEADLINE, Server, check, fail, run

try:
    from selenium import webdriver
    from selenium.common.exceptions import WebDriverException
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    fail("python3-selenium is missing: run scripts/install-deps")

PARTICIPANT2 = [  # assemblies/transcripts/cranfield-participant2.txt
    "Start with one yellow block",
    "Place all red, blue and white objects before the green, purple and yellow block",
    "End with a yellow block",
]


def browser(profile):
    opts = Options()
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1280,800",
              "--hide-scrollbars", "--force-device-scale-factor=1", f"--user-data-dir={profile}", "--no-first-run",
              "--disable-extensions", "--disable-background-networking", "--disable-sync", "--lang=en-US",
              "--disable-features=Translate,MediaRouter", "--proxy-server=direct://", "--proxy-bypass-list=*"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(executable_path=shutil.which("chromedriver") or "/usr/bin/chromedriver"),
                              options=opts)
    driver.set_page_load_timeout(DEADLINE)
    driver.set_script_timeout(DEADLINE)
    # The page's own viewport, whatever the window decorations: 1280 x 800 CSS pixels.
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False})
    return driver


def wait(driver, condition, what):
    try:
        return WebDriverWait(driver, DEADLINE, poll_frequency=0.05).until(lambda d: condition(d))
    except WebDriverException as e:
        fail(f"{what}: not within {DEADLINE} s ({type(e).__name__})")


def js(driver, script, *args):
    return driver.execute_script(script, *args)


def status(driver):
    return js(driver, "return document.getElementById('status').dataset.state")


def advice(driver):
    return js(driver, """return [...document.querySelectorAll('#advice-list li')].map(
        li => [Number(li.dataset.id), li.dataset.retracted === 'true', li.querySelector('.text').firstChild.textContent])""")


def tiles(driver):
    return js(driver, "return [...document.querySelectorAll('#plan-tiles .tile')].map(t => t.dataset.part || '?')")


def graph_loaded(driver):
    return js(driver, """const g = document.getElementById('graph');
        return g.dataset.loaded && g.dataset.loaded === new URL(g.src).pathname + new URL(g.src).search
            && g.complete && g.naturalWidth > 0 ? g.dataset.loaded : ''""")


def version(driver):
    return int(js(driver, "return Number(document.body.dataset.version || 0)"))


def demo(driver):
    return js(driver, "return [...document.querySelectorAll('#demo-list li')].map(li => li.dataset.part)")


def say(driver, line):
    """Types `line` and Enter; returns the answer once this page has it."""
    box = driver.find_element(By.ID, "line")
    box.clear()
    box.send_keys(line)
    js(driver, "document.getElementById('answer').dataset.ok = 'waiting'")
    box.send_keys(Keys.ENTER)
    wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") in ("true", "false"),
         f"the answer to {line!r}")
    return {
        "ok": js(driver, "return document.getElementById('answer').dataset.ok") == "true",
        "said": driver.find_element(By.ID, "answer-input").text,
        "marked": js(driver, "const m = document.querySelector('#answer-input mark'); return m ? m.textContent : null"),
        "text": driver.find_element(By.ID, "answer-text").text,
    }


def settled(driver, what):
    """The trainer is ready and the page shows the newest graph."""
    wait(driver, lambda d: status(d) == "ready" and graph_loaded(d), f"{what}: ready, with the graph drawn")


def screenshot(driver, directory, name):
    path = os.path.join(directory, name)
    driver.save_screenshot(path)
    with open(path, "rb") as f:
        head = f.read(24)
    width, height = struct.unpack(">II", head[16:24])
    check((width, height) == (1280, 800), f"{name} is {width}x{height}, not 1280x800")
    print(f"wrote {path}")


def main(heed, args):
    shots = args[args.index("--screenshots") + 1] if "--screenshots" in args else None
    check(shots is not None, "usage: test_serve_browser.py HEED --screenshots DIR [--pace N] [--method M]")
    os.makedirs(shots, exist_ok=True)
    pace = args[args.index("--pace") + 1] if "--pace" in args else "0"
    method = args[args.index("--method") + 1] if "--method" in args else "improved"
    profile = tempfile.mkdtemp(prefix="heed-chromium-")
    s = Server(heed, "--seed", "1", "--pace", pace, "--method", method)
    driver = None
    try:
        driver = browser(profile)
        driver.get(s.base)
        wait(driver, lambda d: len(d.find_elements(By.CSS_SELECTOR, "#examples li")) >= 3, "the manual's examples")
        settled(driver, "the fresh page")
        check(len(tiles(driver)) == 9, f"nine part tiles: {tiles(driver)}")
        check(advice(driver) == [], "no advice on a fresh page")
        examples = [e.text for e in driver.find_elements(By.CSS_SELECTOR, "#examples li button")]
        check(any("yellow" in e for e in examples), f"the manual speaks of Cranfield's parts: {examples}")
        # The footer: heed --version's version and commit (issue 24).
        v = subprocess.run([heed, "--version"], capture_output=True, text=True, timeout=DEADLINE).stdout.strip()
        footer = driver.find_element(By.TAG_NAME, "footer").text
        check(footer == v.replace("heed ", "Heed ", 1), f"the footer: {footer!r}, heed --version: {v!r}")
        screenshot(driver, shots, "web-start.png")

        # The paper's participant 2, in order: each echo, the advice list, a new graph.
        for i, sentence in enumerate(PARTICIPANT2):
            before = graph_loaded(driver)
            a = say(driver, sentence)
            check(a["ok"] and "understood:" in a["text"], f"participant 2, sentence {i + 1}: {a}")
            wait(driver, lambda d: [x[0] for x in advice(d)] == list(range(1, i + 2)), f"advice {i + 1} in the list")
            settled(driver, f"participant 2, sentence {i + 1}")
            check(graph_loaded(driver) != before, f"the graph was not drawn again after sentence {i + 1}")
            if i == 0:
                check("understood: one yellow faceplate (plate1) first" in a["text"], f"the first echo: {a}")
                check(tiles(driver)[0] == "plate1", f"the plan starts with plate1: {tiles(driver)}")
        plan = tiles(driver)
        check(plan[0] == "plate1" and plan[-1] == "plate2", f"participant 2's plan: {plan}")
        check(set(plan[1:6]) == {"round_peg1", "round_peg2", "square_peg1", "square_peg2", "shaft"},
              f"red, blue and white before green and purple: {plan}")
        driver.find_element(By.ID, "line").clear()
        screenshot(driver, shots, "web-participant2.png")

        # A contradiction: the error, its words marked, nothing changed.
        shown = (advice(driver), tiles(driver), graph_loaded(driver))
        a = say(driver, "Start with the shaft")
        check(not a["ok"] and a["marked"], f"the contradiction's error, with its words marked: {a}")
        check(js(driver, "return document.getElementById('answer').classList.contains('error')"), "the error's colour")
        check((advice(driver), tiles(driver), graph_loaded(driver)) == shown, "the contradiction changed the page")
        a = say(driver, "Put the flux capacitor on top")
        check(not a["ok"] and a["marked"] == "capacitor", f"the word not understood, marked: {a}")
        check((advice(driver), tiles(driver), graph_loaded(driver)) == shown, "the line not understood changed the page")
        screenshot(driver, shots, "web-error.png")

        # The input line's history.
        box = driver.find_element(By.ID, "line")
        box.clear()
        box.send_keys(Keys.ARROW_UP)
        check(box.get_attribute("value") == "Put the flux capacitor on top", "Up: the last line")
        box.send_keys(Keys.ARROW_UP, Keys.ARROW_UP)
        check(box.get_attribute("value") == PARTICIPANT2[2], "Up three times: the third line before")
        box.send_keys(Keys.ARROW_DOWN, Keys.ARROW_DOWN, Keys.ARROW_DOWN)
        check(box.get_attribute("value") == "", "Down back to the empty line")

        # Undo, with the button of the last advice; then said again (advice 4).
        driver.find_element(By.CSS_SELECTOR, "#advice-list li[data-id='3'] button.undo").click()
        wait(driver, lambda d: advice(d)[2] == [3, True, PARTICIPANT2[2]], "advice 3 retracted")
        settled(driver, "after undo")
        a = say(driver, PARTICIPANT2[2])
        check(a["ok"], f"said again: {a}")
        wait(driver, lambda d: len(advice(d)) == 4, "advice 4 in the list")
        settled(driver, "after saying it again")

        # The primitive actions and the physical precedence, on demand.
        driver.find_element(By.ID, "show-actions").click()
        wait(driver, lambda d: d.find_element(By.CSS_SELECTOR, "#plan-tiles .tile .actions").is_displayed(), "the actions")
        check("grasp" in driver.find_element(By.CSS_SELECTOR, "#plan-tiles .tile .actions").text.lower(), "the actions' names")
        driver.find_element(By.ID, "show-physical").click()
        wait(driver, lambda d: "physical=1" in graph_loaded(d), "the graph with the physical precedence")

        # Issue 26, item 20: the plan (JSON) and the graph (SVG) can be downloaded.
        check("physical=1" in driver.find_element(By.ID, "download-graph").get_attribute("href"),
              "the graph's download is the drawing shown")
        plan_json = js(driver, "return document.getElementById('download-plan').dataset.content")
        check(js(driver, "return document.getElementById('download-plan').href").startswith("blob:"), "the plan's download")
        plan = json.loads(plan_json)
        check(plan["plan"] == tiles(driver) and plan["valid"] in (True, False) and "actions" in plan,
              f"the plan's download is the plan shown: {plan_json[:200]}")

        # A second tab: the same state; its forget reaches the first tab live.
        first = driver.current_window_handle
        state = (advice(driver), tiles(driver))
        driver.switch_to.new_window("tab")
        driver.get(s.base)
        wait(driver, lambda d: (advice(d), tiles(d)) == state, "the second tab shows the same state")
        driver.find_element(By.CSS_SELECTOR, "#advice-list li[data-id='4'] button.forget").click()
        wait(driver, lambda d: advice(d)[-1][1], "advice 4 retracted in the second tab")
        driver.switch_to.window(first)
        wait(driver, lambda d: advice(d)[-1][1], "advice 4 retracted in the first tab, live")
        # A reload shows the current state.
        shown = advice(driver)
        driver.refresh()
        wait(driver, lambda d: advice(d) == shown and len(tiles(d)) == 9, "the reloaded page")

        # Issue 23: the Ask button puts the question; an answer in the input line is advice.
        js(driver, "document.getElementById('answer').dataset.ok = 'waiting'")
        driver.find_element(By.ID, "ask").click()
        wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") == "true", "the question")
        question = driver.find_element(By.ID, "answer-text").text
        check(question.startswith("Must ") or question.startswith("Does the order"), f"the question: {question}")
        count = len(advice(driver))
        a = say(driver, "either way")
        check(a["ok"] and "not asked again" in a["text"], f"the answer 'either way': {a}")
        wait(driver, lambda d: len(advice(d)) == count + 1, "the answer in the advice list")
        settled(driver, "after the answer")

        # A demonstration by dragging (issue 23): the parts in the plan's order; the second round
        # peg dragged onto the left half of the first goes just before it (the two are identical
        # and interchangeable in the relation, so the order stays valid); Watch sends :show.
        check(js(driver, "return document.getElementById('demo').hidden"), "the demonstration area is closed at first")
        driver.find_element(By.ID, "demo-start").click()
        wait(driver, lambda d: demo(d) == tiles(d), "the parts to drag, in the plan's order")
        order = demo(driver)
        early, late = sorted(("round_peg1", "round_peg2"), key=order.index)  # the later one is dragged
        target, dragged = (driver.find_element(By.CSS_SELECTOR, f"#demo-list li[data-part='{p}']") for p in (early, late))
        width = target.size["width"]
        ActionChains(driver).click_and_hold(dragged).move_to_element_with_offset(target, -width // 4, 0).release().perform()
        moved = [p for p in order if p != late]
        moved.insert(moved.index(early), late)
        check(moved != order, f"the drag changes the order: {order}")
        wait(driver, lambda d: demo(d) == moved, f"{late} dragged before {early}: {demo(driver)}")
        screenshot(driver, shots, "web-demonstration.png")
        check(js(driver, "return [...document.querySelectorAll('#demo-list li .step')].map(s => s.textContent)")
              == [f"{i + 1}." for i in range(9)], "the steps numbered again after the drag")
        # Alt+Right moves the focused part one place on, Alt+Left back.
        first = driver.find_element(By.CSS_SELECTOR, "#demo-list li:nth-child(2)")  # not plate1: it cannot move
        first.send_keys(Keys.ALT, Keys.ARROW_RIGHT)
        again = list(moved)
        again[1], again[2] = again[2], again[1]
        check(demo(driver) == again, f"Alt+Right: {demo(driver)}")
        first.send_keys(Keys.ALT, Keys.ARROW_LEFT)
        check(demo(driver) == moved, f"Alt+Left: {demo(driver)}")
        js(driver, "document.getElementById('answer').dataset.ok = 'waiting'")
        driver.find_element(By.ID, "demo-watch").click()
        wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") in ("true", "false"), "watched")
        text = driver.find_element(By.ID, "answer-text").text
        check(text.startswith("watched: " + " → ".join(moved) + "\n") and "1 demonstration;" in text, f"the demonstration: {text}")
        check(driver.find_element(By.ID, "answer-input").text == ":show " + " ".join(moved), "the line sent")
        check(js(driver, "return document.getElementById('demo').hidden"), "the demonstration area closes on Watch")

        # The question's answers as buttons (issue 23): Yes to a pair question is advice; a set
        # question's "No, any order" frees its pairs.
        js(driver, "document.getElementById('answer').dataset.ok = 'waiting'")
        driver.find_element(By.ID, "ask").click()
        wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") == "true", "the second question")
        kind = js(driver, "return document.getElementById('answer-buttons').dataset.kind")
        labels = [b.text for b in driver.find_elements(By.CSS_SELECTOR, "#answer-buttons button")]
        expected = {"pair": ["Yes", "No, the other way round", "Either way"], "set": ["Yes, it matters", "No, any order"]}
        check(kind in expected and labels == expected[kind], f"the answer buttons of a {kind} question: {labels}")
        question = driver.find_element(By.ID, "answer-text").text
        count = len(advice(driver))
        js(driver, "document.getElementById('answer').dataset.ok = 'waiting'")
        driver.find_element(By.CSS_SELECTOR, "#answer-buttons button[data-answer='%s']" % ("yes" if kind == "pair" else "no")).click()
        wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") in ("true", "false"), "the answer")
        a = driver.find_element(By.ID, "answer-text").text
        check(driver.find_element(By.ID, "answer-input").text == ("yes" if kind == "pair" else "no"), "the button's words sent")
        check(("accepted as advice" in a) if kind == "pair" else ("in any order" in a), f"the answer to {question!r}: {a}")
        check(not driver.find_element(By.ID, "answer-buttons").is_displayed(), "no answer buttons under an answer")
        wait(driver, lambda d: len(advice(d)) == count + 1, "the button's answer in the advice list")

        errors = [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]
        check(not errors, f"the browser reported errors: {errors}")
        s.stop()

        # An order of 150 parts is longer than a line may be: the page says so and sends nothing.
        path = os.path.join(profile, "g150.toml")
        subprocess.run([heed, "generate", "-n", "150", "-s", "1", "-o", path], check=True, timeout=DEADLINE)
        big = Server(heed, "--seed", "1", "--pace", pace, "--assembly", path)
        try:
            driver.get(big.base)
            wait(driver, lambda d: version(d) > 0, "the 150-part page")
            driver.find_element(By.ID, "demo-start").click()
            wait(driver, lambda d: len(demo(d)) == 150, "150 parts to drag")
            before = version(driver)
            driver.find_element(By.ID, "demo-watch").click()
            wait(driver, lambda d: js(d, "return document.getElementById('answer').dataset.ok") == "false", "the refusal")
            text = driver.find_element(By.ID, "answer-text").text
            check("bytes, more than the 1000 a line may have: give it in a file to heed demo FILE" in text, f"too long: {text}")
            check(driver.find_element(By.ID, "answer-input").text.endswith("…"), "the line shown cut short")
            check(not js(driver, "return document.getElementById('demo').hidden"), "the order stays open to change")
            check(version(driver) == before and advice(driver) == [], "nothing was sent")
        finally:
            big.stop()
    finally:
        if driver is not None:
            driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
        s.stop()


if __name__ == "__main__":
    run(main)
