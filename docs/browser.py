"""The built site as a reader sees it: pages opened in headless Chromium (Selenium with
Debian's chromium-driver), every network request recorded, the math and the images checked.

    python -m docs.browser results/site [--screenshot results/site/screenshots/index.png]

checks the front page and every notebook page and exits non-zero if a page requests anything
outside file:// or localhost, shows unrendered math, or has an image that did not load.
"""

import json
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlparse

from model.core.command_line import Parser
from model.core.files import writable, write_bytes

# Chromium on a machine without a network: no background or component traffic, no sandbox
# (root in a container), a fresh profile per run
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage",
]  # fmt: skip
LOCAL_SCHEMES = {"file", "data", "blob", "about", "chrome", "devtools"}
LOCAL_HOSTS = {"localhost", "127.0.0.1", "::1", "[::1]"}

# the page's text outside code, scripts and rendered math: where raw TeX would show
VISIBLE_TEXT = """
const copy = document.querySelector('article') || document.body;
const clone = copy.cloneNode(true);
clone.querySelectorAll('pre, code, script, style, mjx-container, math, .MathJax')
     .forEach(e => e.remove());
return clone.innerText;
"""
WAIT_FOR_MATHJAX = """
const done = arguments[arguments.length - 1];
if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
  MathJax.startup.promise.then(() => done(true), () => done(false));
} else { done(null); }
"""
IMAGES = """
return Array.from(document.images).map(i => ({src: i.src, complete: i.complete,
                                              width: i.naturalWidth}));
"""


@dataclass
class PageReport:
    url: str
    requests: list[str] = field(default_factory=list)
    math_elements: int = 0  # MathJax output elements
    unrendered_math: int = 0  # the page's math (Sphinx's .math spans) left without output
    raw_math: list[str] = field(default_factory=list)
    images: list[dict] = field(default_factory=list)

    @property
    def outside(self) -> list[str]:
        """Requests that leave file:// and localhost."""
        return [u for u in self.requests if not is_local(u)]

    @property
    def broken_images(self) -> list[str]:
        return [i["src"] for i in self.images if not i["complete"] or i["width"] == 0]

    def problems(self) -> list[str]:
        found = [f"request outside the site: {u}" for u in self.outside]
        found += [f"image not loaded: {u}" for u in self.broken_images]
        found += [f"raw TeX on the page: {t!r}" for t in self.raw_math]
        if self.unrendered_math:
            found.append(f"{self.unrendered_math} math elements not rendered by MathJax")
        return found


def is_local(url: str) -> bool:
    parsed = urlparse(url)
    return parsed.scheme in LOCAL_SCHEMES or (parsed.hostname or "") in LOCAL_HOSTS


def raw_tex(text: str) -> list[str]:
    """Stretches of ``text`` that look like TeX left for MathJax: $…$, \\( or \\[."""
    import re

    found = re.findall(r"\$[^$\s][^$\n]*\$", text)
    found += re.findall(r"\\[(\[].{0,30}", text)
    return found


def chromium(user_data_dir: str, width: int = 1400, height: int = 1000):
    """A headless Chromium driven by chromium-driver, recording the network log."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    browser, driver = shutil.which("chromium"), shutil.which("chromedriver")
    if not browser or not driver:
        raise RuntimeError("chromium and chromedriver are needed: "
                           "bash scripts/install-system-packages")  # fmt: skip
    options = webdriver.ChromeOptions()
    options.binary_location = browser
    for flag in (*CHROMIUM_FLAGS, f"--user-data-dir={user_data_dir}",
                 f"--window-size={width},{height}"):  # fmt: skip
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"performance": "ALL"})
    return webdriver.Chrome(service=Service(executable_path=driver), options=options)


def requests(driver) -> list[str]:
    """The URLs of every request since the last call (Chromium's performance log)."""
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def check(driver, page: Path) -> PageReport:
    """Open ``page`` and report what it requested, its math and its images."""
    from selenium.webdriver.support.ui import WebDriverWait

    driver.set_script_timeout(60)
    requests(driver)  # drop the log of earlier pages
    driver.get(page.resolve().as_uri())
    WebDriverWait(driver, 30).until(lambda d: d.execute_script(
        "return document.readyState") == "complete")  # fmt: skip
    driver.execute_async_script(WAIT_FOR_MATHJAX)
    WebDriverWait(driver, 30).until(lambda d: all(i["complete"] for i in
                                                  d.execute_script(IMAGES)))  # fmt: skip
    report = PageReport(page.resolve().as_uri(), requests=requests(driver))
    report.math_elements = driver.execute_script(
        "return document.querySelectorAll('mjx-container').length")
    report.unrendered_math = driver.execute_script(
        "return Array.from(document.querySelectorAll('.math'))"
        ".filter(e => !e.querySelector('mjx-container')).length")
    report.raw_math = raw_tex(driver.execute_script(VISIBLE_TEXT))
    report.images = driver.execute_script(IMAGES)
    return report


def screenshot(driver, page: Path, path: Path, width: int = 1400) -> None:
    """A screenshot of the whole height of ``page`` (up to 6000 px)."""
    driver.get(page.resolve().as_uri())
    driver.execute_async_script(WAIT_FOR_MATHJAX)
    height = driver.execute_script("return document.documentElement.scrollHeight")
    driver.set_window_size(width, min(int(height) + 100, 6000))
    write_bytes(driver.get_screenshot_as_png(), path)  # atomically


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="python -m docs.browser", description=__doc__)
    parser.add_argument("site", type=Path)
    parser.add_argument("--screenshot", type=Path, help="PNG of the front page")
    args = parser.parse_args(argv)
    if not (args.site / "index.html").is_file():
        parser.error(f"SITE = {str(args.site)!r}: no index.html (not a built site)")
    if args.screenshot:
        if args.screenshot.suffix.lower() != ".png":
            parser.error(f"--screenshot = {str(args.screenshot)!r}: not a .png")
        parser.checked(writable, args.screenshot, "--screenshot")
    pages = [args.site / "index.html", *sorted(args.site.glob("[0-9][0-9]_*.html"))]
    failed = False
    with tempfile.TemporaryDirectory(prefix="chromium-") as profile:
        driver = chromium(profile)
        try:
            for page in pages:
                report = check(driver, page)
                problems = report.problems()
                failed |= bool(problems)
                print(f"{page.name}: {len(report.requests)} requests, {report.math_elements} "
                      f"math elements, {len(report.images)} images"
                      + "".join(f"\n  {p}" for p in problems))  # fmt: skip
            if args.screenshot:
                screenshot(driver, pages[0], args.screenshot)
        finally:
            driver.quit()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
