"""`make mutation-explore`: mutmut's operator mutants of one Python module, in a scratch copy.

Exploration, not the curated target: mutmut (3.x) mutates every operator, constant and call of the
module (hundreds of mutants per module, most of them unrealistic or equivalent), so its survivors are
places to look at, and a realistic bug found there belongs in mutants.toml. It fits this layout once
the whole package, generated/, derivation/ and the compiled library are copied next to the mutated
module (mutmut runs pytest in its own mutants/ folder).

Usage: python tests/mutants/explore.py MODULE [TEST ...]
   e.g. python tests/mutants/explore.py tethered_sim/world/sensors.py tests/test_sensor_statistics.py
"""
from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run import ROOT, env_for, snapshot  # noqa: E402

CONFIG = """
[tool.mutmut]
source_paths = ["{module}"]
also_copy = ["tethered_sim", "derivation", "generated", "build", "examples"]
pytest_add_cli_args = ["-p", "no:cacheprovider", "-x", "-q"]
pytest_add_cli_args_test_selection = {tests}
"""


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or not (ROOT / argv[0]).is_file():
        print(__doc__)
        return 2
    module, tests = argv[0], argv[1:] or ["tests"]
    mutmut = shutil.which("mutmut", path=str(Path(sys.executable).parent))
    if mutmut is None:
        print("mutmut is not installed: pip install 'mutmut==3.10.0' (make mutation-explore does)")
        return 2
    work = Path(tempfile.mkdtemp(prefix="tethered-mutmut-"))
    try:
        snapshot(ROOT, work)
        with open(work / "pyproject.toml", "a") as fh:
            fh.write(CONFIG.format(module=module, tests="[" + ", ".join(f'"{t}"' for t in tests) + "]"))
        env = env_for(work)
        env.pop("PYTHONPATH")                       # mutmut puts its mutants/ folder first itself
        subprocess.run([mutmut, "run"], cwd=work, env=env, check=False)
        res = subprocess.run([mutmut, "results"], cwd=work, env=env, capture_output=True, text=True)
        survivors = [ln.split(":")[0].strip() for ln in res.stdout.splitlines() if ln.strip().endswith("survived")]
        print(f"\n{len(survivors)} surviving mutants of {module} (tests: {' '.join(tests)}):")
        for name in survivors:
            show = subprocess.run([mutmut, "show", name], cwd=work, env=env, capture_output=True, text=True)
            changed = [ln for ln in show.stdout.splitlines() if ln.startswith(("-", "+")) and not ln.startswith(("---", "+++"))]
            print(f"  {name}: {' | '.join(changed)[:160]}")
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())
