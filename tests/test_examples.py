"""The examples run: examples/tour.py end to end, the example files through the configuration."""
import subprocess
import sys
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parent.parent


def test_tour_script_runs(tmp_path):
    out = tmp_path / "tour"
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "tour.py"), str(out)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert len(lines) == 6 and all("ok" in line or "frames" in line for line in lines), proc.stdout
    assert "sweep: 4 of 4 runs ok; l_rms per run: " in proc.stdout and "e-0" in lines[2]
    for name in ("log.csv", "summary.json", "outputs.png", "estimates.png", "trajectory3d.png", "inputs.png"):
        assert (out / "run" / name).stat().st_size > 0
    assert Image.open(out / "run.gif").n_frames == 50


def test_readme_sweep_rerun_command_is_the_one_the_tool_writes(tmp_path):
    """The README's sweep file and its example re-run command (run 1) agree with what the tool derives."""
    import re

    from tethered_sim.campaign.spec import load_sweep, make_task, rerun_command

    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Monte Carlo sweeps"):]
    toml = re.search(r"```toml\n(.*?)```", section, re.S).group(1)
    shown = re.search(r"```sh\n(tethered-sim run --case .*?)```", section, re.S).group(1)
    (tmp_path / "s.toml").write_text(toml)
    written = rerun_command(make_task(load_sweep(tmp_path / "s.toml"), 1), out="sweep-run-00001")
    assert " ".join(shown.replace("\\\n", " ").split()) == written
