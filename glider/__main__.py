"""``python -m glider`` is the ``glider`` command."""

from .cli import run

run()
