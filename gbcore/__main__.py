"""``python -m gbcore``: see :mod:`gbcore.cli`."""
import sys

from .cli import main

sys.exit(main())
