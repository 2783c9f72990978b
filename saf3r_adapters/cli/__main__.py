"""``python -m saf3r_adapters.cli``: the ``saf3r`` command (as torchrun launches it)."""
import sys

from saf3r_adapters.cli import main

sys.exit(main())
