"""Where the tests find data kept outside the repository: ``$SAF3R_TEST_DATA``, else ``../shared`` beside the
checkout (photos in ``data/kitchen``, the original SAF3R profiles in ``reference/seed-profiles``, upstream sources
in ``upstream``). Tests that need a missing folder skip and name it."""
import os
from pathlib import Path

SHARED = Path(os.environ.get("SAF3R_TEST_DATA") or Path(__file__).resolve().parents[1].parent / "shared")
KITCHEN = SHARED / "data" / "kitchen"
SEED_PROFILES = SHARED / "reference" / "seed-profiles"
