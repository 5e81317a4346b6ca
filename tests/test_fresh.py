"""The committed generated code is fresh: its stamp matches the derivation sources and versions."""
import re
from pathlib import Path

from derivation.codegen import source_stamp

GENERATED = Path(__file__).resolve().parent.parent / "generated"


def test_generated_stamp_is_current():
    files = sorted(GENERATED.glob("*.c"))
    assert files, "no generated C"
    want = source_stamp()
    for f in files:
        head = f.read_text()[:2000]
        assert head.startswith("/* GENERATED FILE -- DO NOT EDIT."), f.name
        m = re.search(r"stamp: ([0-9a-f]{16})", head)
        assert m, f"{f.name} has no stamp"
        assert m.group(1) == want, (f"{f.name} is stale (stamp {m.group(1)}, derivation {want}): "
                                    "run `make generate` and commit generated/")
