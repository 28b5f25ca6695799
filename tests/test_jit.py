"""The kernel cache key (grouser/_jit.py): every file a kernel can reach, and nothing else, so
editing the compiler, the specs or the CLI keeps the compiled kernels while editing a kernel or a
column constant it folds throws them away."""
from pathlib import Path

import grouser._jit as jit

ROOT = Path(jit.__file__).parent


def test_the_key_covers_kernels_and_their_constants_only():
    files = {str(f.relative_to(ROOT)) for f in jit._kernel_sources(ROOT)}
    for reached in ("sim/step.py", "sim/recorder.py", "track/segmented/forces.py", "track/massless/soil.py",
                    "model/layout.py", "model/segmented.py", "model/soil.py", "terrain/model.py", "tables.py"):
        assert reached in files, reached
    for not_reached in ("compiler/compile.py", "compiler/gear.py", "sim/run.py", "spec/scenario.py", "cli.py",
                        "track/registry.py", "track/massless/__init__.py", "report/core.py"):
        assert not_reached not in files, not_reached
