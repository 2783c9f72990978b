"""Where the tests find data kept outside the repository: ``$SAF3R_TEST_DATA``, else ``../shared`` beside the
checkout (photos in ``data/kitchen``, the original SAF3R profiles in ``reference/seed-profiles``, upstream sources
in ``upstream``). Tests that need a missing folder skip and name it. Also where the device runs committed under
``benchmarks/results`` are, for the tests that check code against what a run measured."""
import os
from pathlib import Path

SHARED = Path(os.environ.get("SAF3R_TEST_DATA") or Path(__file__).resolve().parents[1].parent / "shared")
KITCHEN = SHARED / "data" / "kitchen"
SEED_PROFILES = SHARED / "reference" / "seed-profiles"
RESULTS = Path(__file__).resolve().parents[1] / "benchmarks" / "results"
RUN4 = RESULTS / "h200-2026-12-16-run4"
RUN5 = RESULTS / "h200-2026-12-21-run5"
RUN6 = RESULTS / "h100-2026-12-22-run6"
RUN8 = RESULTS / "h100-2026-12-22-run8"


def kitchen_photos(folder: Path, count: int) -> Path:
    """The first ``count`` kitchen photos (by name) copied into ``folder``, made if missing; skips the calling test,
    naming the folder, when the photos are not there."""
    import shutil

    import pytest

    if not KITCHEN.is_dir():
        pytest.skip(f"test photos not found at {KITCHEN} (set SAF3R_TEST_DATA)")
    folder.mkdir(parents=True, exist_ok=True)
    for path in sorted(KITCHEN.glob("*.jpg"))[:count]:
        shutil.copy(path, folder / path.name)
    return folder
