"""The README's "Python" section runs as written: every ```python block is executed, and
every ```sh block that calls build/python-venv/bin/python is run from the repository root
(with this interpreter). ```text blocks (the 10^4-run Monte Carlo, minutes long) are not."""

import pathlib
import re
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def section():
    text = (REPO / "README.md").read_text()
    start = text.index("\n## Python\n")
    end = text.index("\n## ", start + 1)
    return text[start:end]


def blocks(lang):
    return re.findall(rf"```{lang}\n(.*?)```", section(), re.S)


def test_the_section_has_code():
    assert len(blocks("python")) >= 4
    assert any("hosm.sweep" in b for b in blocks("sh"))


@pytest.mark.parametrize("i", range(len(blocks("python"))))
def test_python_block(i, capsys):
    exec(compile(blocks("python")[i], f"README.md python block {i}", "exec"), {})
    assert capsys.readouterr().out.strip()


def test_sh_blocks_that_run_python(tmp_path):
    ran = 0
    for block in blocks("sh"):
        command = block.replace("\\\n", " ").strip()
        if not command.startswith("build/python-venv/bin/python "):
            continue
        command = command.replace("build/python-venv/bin/python", sys.executable, 1)
        command = command.replace("build/sweep-readme", str(tmp_path / "sweep-readme"))
        r = subprocess.run(command, shell=True, cwd=REPO, capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, r.stderr
        for name in ("result.parquet", "heatmap_max_abs_sigma.png", "heatmap_hf_fraction.png"):
            assert (tmp_path / "sweep-readme" / name).exists()
        ran += 1
    assert ran == 1
