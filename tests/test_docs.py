"""The documentation site builds with warnings as errors, covers every module, and shows
in a real browser.

The browser is Debian's headless Chromium: CI installs it (.ci/run) and sets
WETSIM_REQUIRE_BROWSER=1, so that the browser test fails, rather than skips, without it.
"""

import os
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import wetsim

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """The site built by ``mkdocs build --strict`` (any warning fails it)."""
    folder = tmp_path_factory.mktemp("site")
    result = subprocess.run([str(BIN / "mkdocs"), "build", "--strict", "--site-dir",
                             str(folder)], cwd=ROOT, capture_output=True, text=True,
                            env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return folder


def test_the_site_has_the_guide_the_reference_the_theory_and_the_api(site):
    for page in ("index.html", "guide/index.html", "configuration/index.html",
                 "theory/index.html", "findings/index.html", "architecture/index.html",
                 "changelog/index.html", "api/physics/index.html"):
        assert (site / page).exists(), page
    reference = (site / "configuration" / "index.html").read_text()
    assert "substrate.h_over_a" in reference and "studies.NAME.resolution.extent" in reference
    api = (site / "api" / "physics" / "index.html").read_text()
    assert "ElasticProblem" in api and "eqs. 3-8" in api


def test_every_module_is_on_an_api_page():
    pages = "".join(path.read_text() for path in (ROOT / "docs" / "api").glob("*.md"))
    modules = [module.name for module in pkgutil.walk_packages(wetsim.__path__, "wetsim.")
               if not module.ispkg and not module.name.endswith("__main__")]
    assert len(modules) > 30
    for name in modules:          # a layer's package is its page's heading
        assert f"::: {name}\n" in pages, name


@pytest.mark.skipif(not BROWSER and not os.environ.get("WETSIM_REQUIRE_BROWSER"),
                    reason="no Chromium (CI installs it and requires it)")
def test_the_site_shows_in_a_headless_browser(site, tmp_path):
    """Chromium renders the home page and the configuration reference: the DOM it builds
    has the text, and its screenshot is a drawn page, not a blank one."""
    assert BROWSER, "Chromium is required (WETSIM_REQUIRE_BROWSER is set) but not installed"
    options = [BROWSER, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars"]
    home = (site / "index.html").as_uri()
    dom = subprocess.run([*options, "--dump-dom", home], capture_output=True, text=True,
                         timeout=120).stdout
    assert "Neumann's law" in dom and "Configuration reference" in dom
    shot = tmp_path / "reference.png"
    subprocess.run([*options, "--window-size=1280,1200", f"--screenshot={shot}",
                    (site / "configuration" / "index.html").as_uri()], capture_output=True,
                   timeout=120)
    import matplotlib.image

    pixels = matplotlib.image.imread(shot)
    assert pixels.shape[:2] == (1200, 1280)
    assert pixels[..., :3].std() > 0.05          # text, tables and a header, not one colour
