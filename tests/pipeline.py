"""The pipeline in a temporary folder, for the tests that run Snakemake (not a test file).

The tests import it by name: pytest puts this folder on the path of its test modules.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def copy_pipeline(folder, config=None, profiles=True):
    """The Snakefile, workflow/ and (unless ``profiles`` is false) profiles/ in ``folder``,
    with ``config`` as config/config.yaml (the repository's config/, scenes included, when
    None): what a user's run reads, the default profile included."""
    folder = Path(folder)
    shutil.copy(ROOT / "Snakefile", folder / "Snakefile")
    shutil.copytree(ROOT / "workflow", folder / "workflow")
    if config is None:
        shutil.copytree(ROOT / "config", folder / "config")
    else:
        (folder / "config").mkdir()
        (folder / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    if profiles:
        shutil.copytree(ROOT / "profiles", folder / "profiles")
    return folder


def snakemake(folder, *args, env=None):
    """``snakemake *args`` in ``folder`` (output captured)."""
    return subprocess.run([*SNAKEMAKE, *args], cwd=folder, capture_output=True, text=True,
                          env=env)
