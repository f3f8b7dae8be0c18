"""Headless Chromium for the tests that open randvib's pages as a user would (``.ci/run``
installs Debian's chromium; without one these tests skip)."""

import re
import shutil
import subprocess

import pytest

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]

#: Injected into a COPY of the page (the page users get carries no script): once the page has
#: loaded, count the images that decoded to a non-empty bitmap.
PROBE = """<script>window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; });
  document.body.setAttribute("data-probe-total", imgs.length);
  document.body.setAttribute("data-probe-loaded", ok.length);
  document.body.setAttribute("data-probe-widths", imgs.map(function (i) {
    return i.naturalWidth; }).join(","));
});</script>"""


def browser():
    """The path of a Chromium-like browser, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def require_browser():
    path = browser()
    if path is None:
        pytest.skip("no browser could be found or installed here (.ci/run installs Debian's "
                    "chromium); the HTML was not rendered")
    return path


def screenshot(page, png, profile_dir, size="1200,3000"):
    """Render ``page`` (a Path) to ``png``; returns the image array (rows, cols, channels)."""
    import matplotlib.image as mpimg

    subprocess.run([require_browser(), *FLAGS, f"--user-data-dir={profile_dir}",
                    f"--window-size={size}", f"--screenshot={png}", page.as_uri()],
                   check=True, capture_output=True, timeout=120)
    return mpimg.imread(png)


def probe_images(page, copy, profile_dir):
    """Load a copy of ``page`` with :data:`PROBE`: (images, decoded images, widths in px)."""
    copy.write_text(page.read_text(encoding="utf-8").replace("</body>", PROBE + "</body>"),
                    encoding="utf-8")
    dom = subprocess.run([require_browser(), *FLAGS, f"--user-data-dir={profile_dir}",
                          "--virtual-time-budget=10000", "--dump-dom", copy.as_uri()],
                         check=True, capture_output=True, text=True, timeout=120).stdout
    total = int(re.search(r'data-probe-total="(\d+)"', dom).group(1))
    loaded = int(re.search(r'data-probe-loaded="(\d+)"', dom).group(1))
    widths = [int(w) for w in re.search(r'data-probe-widths="([\d,]*)"', dom).group(1)
              .split(",") if w]
    return total, loaded, widths, dom
