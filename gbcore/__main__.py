"""``python -m gbcore``: see :mod:`gbcore.cli`.

Examples
--------
>>> import subprocess, sys
>>> r = subprocess.run([sys.executable, "-m", "gbcore", "groups", "--clearance",
...                     "-1"], capture_output=True, text=True)
>>> r.returncode, r.stderr.strip()
(2, 'gbcore groups: error: --clearance must be a number in [3.93701e-06, 3937.01] (in); got -1.0')
"""
import sys

from .cli import main

if __name__ == "__main__":        # not when a spawned worker process re-imports the main module
    sys.exit(main())
