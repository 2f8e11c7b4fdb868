"""``python -m glider`` is the ``glider`` command."""

import sys

from .cli import main

sys.exit(main())
