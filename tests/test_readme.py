"""The README's two commands are the ones CI and newcomers run."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_ci_runs_the_readme_test_command():
    readme = ROOT.joinpath("README.md").read_text().splitlines()
    commands = [line.strip() for line in readme[:20] if line.startswith("    python3 -m venv")]
    assert len(commands) == 2 and "snakemake --cores 2" in commands[0]
    assert commands[1] in ROOT.joinpath(".ci", "run").read_text().splitlines()
