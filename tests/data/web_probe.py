"""Drives eulerlab's web page (target/web/) in Debian's headless Chromium, as a student would,
and prints what it saw as one JSON object: the page's state after each step (its own
`page_state()`), the console's errors, the note line, the downloads, and the screenshots it
wrote. tests/web.rs runs it and judges; benches/web_page.sh runs it with --bench for timings.

Usage: web_probe.py SITE_DIR OUT_DIR [--bench]
"""

import functools
import http.server
import json
import os
import sys
import tempfile
import threading
import time

from selenium import webdriver
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.action_builder import ActionBuilder
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.chrome.service import Service

SIZE = (1280, 800)


def serve(site):
    """A static server on a free port of 127.0.0.1, as any host would serve the folder."""
    handler = functools.partial(QuietHandler, directory=site)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".js": "text/javascript"}

    def log_message(self, *args):
        pass


def browser(downloads, extra_flags=()):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ["--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader",
                 "--use-angle=swiftshader", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run",
                 "--disable-quic", "--disable-dev-shm-usage", "--force-device-scale-factor=1",
                 f"--window-size={SIZE[0]},{SIZE[1]}",
                 f"--user-data-dir={tempfile.mkdtemp(prefix='eulerlab-chromium-')}",
                 *extra_flags]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    options.add_experimental_option("prefs", {
        "download.default_directory": downloads,
        "download.prompt_for_download": False,
    })
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    # The page's own size, whatever the browser's frame around it takes.
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": SIZE[0], "height": SIZE[1], "deviceScaleFactor": 1,
                            "mobile": False})
    driver.execute_cdp_cmd("Page.setDownloadBehavior",
                           {"behavior": "allow", "downloadPath": downloads})
    return driver


def state(driver):
    text = driver.execute_script(
        "return window.eulerlab && window.eulerlab.page_state ? window.eulerlab.page_state() : null")
    return json.loads(text) if text else None


def note(driver):
    return driver.execute_script(
        "const n = document.getElementById('note'); return n.className === 'shown' ? n.textContent : ''")


def wait_for(driver, test, seconds=60):
    """Polls the page's state until `test` holds; returns the state (or the last one seen)."""
    end = time.time() + seconds
    seen = None
    while time.time() < end:
        seen = state(driver)
        if seen is not None and test(seen):
            return seen
        if note(driver) and seen is None:
            return None
        time.sleep(0.1)
    return seen


def frames_after(driver, count, seconds=60):
    """Waits until `count` more frames are drawn (the page has caught up with its input), or
    until it has drawn none for half a second: it draws nothing while idle."""
    start = (state(driver) or {}).get("frames", 0)
    end = time.time() + seconds
    seen, still = state(driver), 0
    while time.time() < end:
        if seen is not None and seen.get("frames", 0) >= start + count:
            return seen
        if note(driver) and seen is None:
            return None
        time.sleep(0.1)
        now = state(driver)
        still = still + 1 if now and seen and now.get("frames") == seen.get("frames") else 0
        seen = now
        if still >= 5:
            return seen
    return seen


def settled(driver, seconds=10):
    """Waits until the page has drawn no frame for 0.3 s (it draws nothing while idle)."""
    end = time.time() + seconds
    seen, still = state(driver), 0
    while time.time() < end and still < 3:
        time.sleep(0.1)
        now = state(driver)
        still = still + 1 if now and seen and now.get("frames") == seen.get("frames") else 0
        seen = now
    return seen


def errors(driver):
    return [entry["message"] for entry in driver.get_log("browser")
            if entry["level"] == "SEVERE"]


def ax_tree(driver):
    """The page's accessibility tree as the browser gives it to a screen reader (DevTools'
    `Accessibility.getFullAXTree`): each node not ignored, as role, name, value, focused."""
    nodes = driver.execute_cdp_cmd("Accessibility.getFullAXTree", {})["nodes"]
    told = []
    for node in nodes:
        if node.get("ignored"):
            continue
        said = {key: node[key]["value"] for key in ("role", "name", "value", "description")
                if key in node and node[key].get("value") not in (None, "")}
        for prop in node.get("properties", []):
            if prop["name"] == "focused" and prop["value"].get("value"):
                said["focused"] = True
        told.append(said)
    return told


def active_descendant(driver):
    """The node the page says has the focus (the canvas's `aria-activedescendant`), as the
    accessibility tree gives it: role, name, value; None where there is none."""
    for node in driver.execute_cdp_cmd("Accessibility.getFullAXTree", {})["nodes"]:
        for prop in node.get("properties", []):
            if prop["name"] == "activedescendant":
                related = prop["value"]["relatedNodes"][0]["backendDOMNodeId"]
                part = driver.execute_cdp_cmd("Accessibility.getPartialAXTree",
                                              {"backendNodeId": related,
                                               "fetchRelatives": False})["nodes"]
                return {key: part[0][key]["value"] for key in ("role", "name", "value")
                        if key in part[0] and part[0][key].get("value") not in (None, "")}
    return None


def canvas(driver):
    return driver.find_element(By.ID, "view")


def open_page(driver, base, query=""):
    started = time.time()
    driver.get(base + ("?" + query if query else ""))
    seen = wait_for(driver, lambda s: s.get("first_frame_ms") is not None and s.get("frames", 0) >= 3)
    return seen, time.time() - started


def press(driver, *keys):
    for key in keys:
        ActionChains(driver).send_keys(key).perform()
        frames_after(driver, 1)


def drag(driver, start, by, steps=10):
    """Drags with the mouse from `start` (page pixels) by `by`, in `steps` moves."""
    actions = ActionBuilder(driver, duration=0)
    pointer = actions.pointer_action
    pointer.move_to_location(int(start[0]), int(start[1]))
    pointer.pointer_down()
    for i in range(1, steps + 1):
        pointer.move_to_location(int(start[0] + by[0] * i / steps), int(start[1] + by[1] * i / steps))
        pointer.pause(0.05)
    pointer.pointer_up()
    actions.perform()
    return frames_after(driver, 2)


def downloaded(folder, name, seconds=30):
    path = os.path.join(folder, name)
    end = time.time() + seconds
    while time.time() < end:
        if os.path.exists(path) and not os.path.exists(path + ".crdownload"):
            return path
        time.sleep(0.1)
    return None


PHONES = {"phone": (390, 844), "phone-turned": (844, 390)}

# How many quick drags, and how many that rest a second before moving, a phone's view gets.
QUICK_DRAGS, RESTING_DRAGS = 16, 4


def touch(driver, kind, points):
    driver.execute_cdp_cmd("Input.dispatchTouchEvent",
                           {"type": kind, "touchPoints": [{"x": x, "y": y} for x, y in points]})


def finger(driver, start, by, rest=0.0, steps=2):
    """One finger on the page from `start` (CSS pixels) moved by `by` in `steps` moves, after
    resting `rest` seconds, then lifted; the page's state once it has drawn the result. (Each
    move waits for its frame, which software WebGL draws at three times the CSS pixels in
    about a second.)"""
    x, y = start
    touch(driver, "touchStart", [(x, y)])
    time.sleep(rest)
    for i in range(1, steps + 1):
        touch(driver, "touchMove", [(x + by[0] * i / steps, y + by[1] * i / steps)])
        time.sleep(0.016)
    touch(driver, "touchEnd", [])
    return settled(driver)


def phone(driver, base, size, screenshot):
    """A phone of `size` CSS pixels at a device scale of 3 with touch: what it shows, whether
    one finger orbits the view every time, and what a swipe on θ's slider does."""
    width, height = size
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": width, "height": height, "deviceScaleFactor": 3,
                            "mobile": True})
    driver.execute_cdp_cmd("Emulation.setTouchEmulationEnabled",
                           {"enabled": True, "maxTouchPoints": 5})
    open_page(driver, base)
    seen = settled(driver)
    report = {"state": seen, "screen": driver.execute_script(
        "const c = document.getElementById('view');"
        "return {inner: [innerWidth, innerHeight], ratio: devicePixelRatio,"
        " buffer: [c.width, c.height], css: [c.clientWidth, c.clientHeight]}")}
    driver.save_screenshot(screenshot)
    # One finger across the middle of the view, left and right in turn.
    view = seen["view_rect"]
    middle = ((view[0] + view[2]) / 2, (view[1] + view[3]) / 2)
    orbits = []
    for i in range(QUICK_DRAGS + RESTING_DRAGS):
        before = state(driver)["view"]
        after = finger(driver, middle, (50 if i % 2 == 0 else -50, 0),
                       rest=1.0 if i >= QUICK_DRAGS else 0.0)
        orbits.append(after["view"] != before)
    report["orbits"] = orbits
    # θ's slider: a swipe up from three quarters along its rail, then one along it from its
    # handle (the rail in points, which are CSS pixels here).
    now = state(driver)
    rail = now["slider_rails"][1]
    middle_y = (rail[1] + rail[3]) / 2
    swiped = finger(driver, (rail[0] + 0.75 * (rail[2] - rail[0]), middle_y), (3, -120))
    report["swipe_up"] = {"before": now, "state": swiped}
    swiped = state(driver)
    rail = swiped["slider_rails"][1]
    radius = (rail[3] - rail[1]) / 2.5
    handle = rail[0] + radius + (rail[2] - rail[0] - 2 * radius) * swiped["angles_deg"][1] / 180.0
    report["swipe_along"] = {"before": swiped, "state": finger(
        driver, (handle, (rail[1] + rail[3]) / 2), (40, 2))}
    report["errors"] = errors(driver)
    return report


def probe(site, out):
    report = {}
    downloads = tempfile.mkdtemp(prefix="eulerlab-downloads-")
    server = serve(site)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    driver = browser(downloads)
    try:
        # The page as a student first sees it.
        seen, _ = open_page(driver, base)
        report["default"] = {"state": seen, "note": note(driver), "errors": errors(driver),
                             "loading_hidden": driver.execute_script(
                                 "return document.getElementById('loading').hidden"),
                             "loaded": driver.execute_script(
                                 "return document.getElementById('loaded').value")}
        driver.save_screenshot(os.path.join(out, "web-default.png"))

        # Keys: the view's arrows move the selected angle (θ, as the panel says), a degree a press.
        ActionChains(driver).move_to_element_with_offset(canvas(driver), 300, 0).click().perform()
        frames_after(driver, 2)
        press(driver, *[Keys.ARROW_RIGHT] * 5)
        report["keys"] = {"state": frames_after(driver, 2), "errors": errors(driver)}
        # Shift+Right orbits the view 5° (the press and Shift's release reach the page at once).
        ActionChains(driver).key_down(Keys.SHIFT).send_keys(Keys.ARROW_RIGHT).key_up(Keys.SHIFT).perform()
        report["shift_key"] = {"state": frames_after(driver, 2), "errors": errors(driver)}
        driver.save_screenshot(os.path.join(out, "web-keys.png"))

        # The address bar follows the view once it holds still (no new history entry), and a
        # reload opens what was shown.
        history = driver.execute_script("return history.length")
        time.sleep(1.0)
        frames_after(driver, 2)
        address = {"url": driver.current_url, "before": state(driver),
                   "history_added": driver.execute_script("return history.length") - history}
        driver.refresh()
        wait_for(driver, lambda s: s.get("first_frame_ms") is not None and s.get("frames", 0) >= 3)
        address["reloaded"] = frames_after(driver, 2)
        address["errors"] = errors(driver)
        report["address_bar"] = address

        # A slider dragged: θ's rail, from its handle, 30 pixels to the right.
        now = state(driver)
        rail = now["slider_rails"][1]
        ppp = now["pixels_per_point"]
        theta = now["angles_deg"][1]
        left, top, right, bottom = [v * ppp for v in rail]
        radius = (bottom - top) / 2.5
        handle = left + radius + (right - left - 2 * radius) * theta / 180.0
        report["drag"] = {"before": now,
                          "state": drag(driver, (handle, (top + bottom) / 2), (30, 0)),
                          "errors": errors(driver)}
        driver.save_screenshot(os.path.join(out, "web-slider-dragged.png"))

        # The PNG download (S), and the SVG one, of the view in use: the lecture's default
        # view, opened afresh.
        seen, _ = open_page(driver, base)
        driver.execute_script("window.eulerlab.download('svg')")
        frames_after(driver, 2)
        svg = downloaded(downloads, "figure.svg")
        ActionChains(driver).move_to_element_with_offset(canvas(driver), 300, 0).click().perform()
        frames_after(driver, 2)
        ActionChains(driver).send_keys("s").perform()
        png = downloaded(downloads, "figure.png", 60)
        report["downloads"] = {"svg": svg, "png": png, "state": frames_after(driver, 2),
                               "errors": errors(driver)}

        # A lesson step is a history entry of its own: PageDown adds one, Back returns to the
        # step before.
        open_page(driver, base, "lesson=3")
        ActionChains(driver).move_to_element_with_offset(canvas(driver), 300, 0).click().perform()
        frames_after(driver, 2)
        history = driver.execute_script("return history.length")
        press(driver, Keys.PAGE_DOWN)
        stepped = wait_for(driver, lambda s: s.get("step") == 4, 10)
        frames_after(driver, 2)
        back = {"stepped": stepped, "url": driver.current_url,
                "history_added": driver.execute_script("return history.length") - history}
        driver.back()
        back["returned"] = wait_for(driver, lambda s: s.get("step") == 3, 10)
        back["url_returned"] = driver.current_url
        back["errors"] = errors(driver)
        report["back"] = back

        # What a screen reader is given: the browser's accessibility tree, on lesson step 1
        # and then as Tab moves the focus and a key moves θ.
        driver.execute_cdp_cmd("Accessibility.enable", {})
        open_page(driver, base, "lesson=1")
        settled(driver)
        reader = {"tree": ax_tree(driver), "state": state(driver)}
        ActionChains(driver).move_to_element_with_offset(canvas(driver), 300, 0).click().perform()
        settled(driver)
        focused = []
        for _ in range(6):
            ActionChains(driver).send_keys(Keys.TAB).perform()
            settled(driver)
            focused.append(active_descendant(driver))
        reader["focused_after_tabs"] = focused
        # Esc lets the focus go; then Right turns the lesson's page, as a clicker does.
        ActionChains(driver).send_keys(Keys.ESCAPE).perform()
        settled(driver)
        ActionChains(driver).send_keys(Keys.ARROW_RIGHT).perform()
        settled(driver)
        reader["heard"] = driver.execute_script(
            "const h = document.getElementById('heard'); return h ? h.textContent : null")
        reader["errors"] = errors(driver)
        report["screen_reader"] = reader

        # Links: a lesson step in presenter mode, gimbal lock, a bad value.
        seen, _ = open_page(driver, base, "lesson=5&presenter=1")
        seen = frames_after(driver, 5)
        report["lesson"] = {"state": seen, "note": note(driver), "errors": errors(driver)}
        driver.save_screenshot(os.path.join(out, "web-lesson-5-presenter.png"))
        seen, _ = open_page(driver, base, "zyz=30,0,60")
        report["gimbal_lock"] = {"state": seen, "note": note(driver), "errors": errors(driver)}
        driver.save_screenshot(os.path.join(out, "web-gimbal-lock.png"))
        seen, _ = open_page(driver, base, "zyz=30,abc,60&view=25,20")
        report["bad_link"] = {"state": frames_after(driver, 3), "note": note(driver),
                              "errors": errors(driver)}
        press(driver, Keys.ARROW_RIGHT)
        report["bad_link"]["after_a_key"] = state(driver)
        driver.save_screenshot(os.path.join(out, "web-bad-link.png"))

    finally:
        driver.quit()

    # Phones, as a real one is: three device pixels to the CSS pixel, touch, held upright and
    # turned; fingers sent as touches through the DevTools protocol.
    for name, size in PHONES.items():
        driver = browser(downloads)
        try:
            report[name] = phone(driver, base, size, os.path.join(out, f"web-{name}.png"))
        finally:
            driver.quit()

    # A browser without WebGL (nor WebGPU): the page says so.
    driver = browser(downloads, ["--disable-webgl", "--disable-webgpu", "--disable-3d-apis"])
    try:
        driver.get(base)
        end = time.time() + 60
        while time.time() < end and not note(driver):
            time.sleep(0.1)
        report["no_webgl"] = {"note": note(driver), "state": state(driver),
                              "canvas_shown": driver.execute_script(
                                  "return getComputedStyle(document.getElementById('view')).display !== 'none'")}
        driver.save_screenshot(os.path.join(out, "web-no-webgl.png"))
    finally:
        driver.quit()
        server.shutdown()
    return report


# How the browser draws: the software WebGL2 CI's tests use (SwiftShader, Chromium's own),
# and WebGL2 through ANGLE on Mesa's llvmpipe, the driver the native window draws with on
# this machine (what a browser allowed to use the system's GL driver does).
ROUTES = {
    "swiftshader": [],
    "llvmpipe": ["--use-gl=angle", "--use-angle=gl-egl", "--ignore-gpu-blocklist"],
}

# How long a page is kept open before the next visit, for V8 to keep its optimised code:
# it caches a module's code two seconds after compiling it (`--wasm-caching-timeout-ms`).
DWELL = 4.0


def visit(driver, base, dwell=0.0):
    """One visit from a blank page; its first frame (ms after navigation)."""
    driver.get("about:blank")
    seen, _ = open_page(driver, base)
    time.sleep(dwell)
    return round(seen["first_frame_ms"], 1), f'{seen["backend"]}: {seen["adapter"]}'


def bench(site, out, runs):
    """Navigation to the first frame showing the view, on each route, for three visits: the
    first in a browser just started, a new one in a browser already running (the page left
    at once, before V8 caches its code), and a return (each page kept open DWELL seconds);
    then a dragged frame's time, on SwiftShader."""
    downloads = tempfile.mkdtemp(prefix="eulerlab-downloads-")
    server = serve(site)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    report = {}
    try:
        for route, flags in ROUTES.items():
            first, new, back = [], [], []
            for _ in range(3):
                driver = browser(downloads, flags)
                try:
                    first.append(visit(driver, base)[0])
                finally:
                    driver.quit()
            driver = browser(downloads, flags)
            try:
                visit(driver, base)
                new = [visit(driver, base)[0] for _ in range(runs)]
                visit(driver, base, DWELL)
                back = [visit(driver, base, DWELL)[0] for _ in range(runs)]
                backend = visit(driver, base)[1]
            finally:
                driver.quit()
            report[route] = {"first_visit_ms": first, "new_visit_ms": new,
                             "return_visit_ms": back, "backend": backend}
        driver = browser(downloads)
        try:
            visit(driver, base)
            # The camera dragged across the view for 200 moves, as fast as the page takes them.
            ActionChains(driver).move_to_element_with_offset(canvas(driver), 300, 0).click().perform()
            frames_after(driver, 3)
            before = state(driver)["frames"]
            started = time.time()
            actions = ActionBuilder(driver, duration=0)
            pointer = actions.pointer_action
            pointer.move_to_location(900, 400)
            pointer.pointer_down()
            for i in range(200):
                pointer.move_to_location(900 + (i % 40) * 4 - 80, 400)
                pointer.pause(0.005)
            pointer.pointer_up()
            actions.perform()
            elapsed = time.time() - started
            report["drag_frames"] = state(driver)["frames"] - before
            report["drag_seconds"] = elapsed
        finally:
            driver.quit()
    finally:
        server.shutdown()
    return report


if __name__ == "__main__":
    site_dir, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    if "--bench" in sys.argv:
        print(json.dumps(bench(site_dir, out_dir, 5)))
    else:
        print(json.dumps(probe(site_dir, out_dir)))
