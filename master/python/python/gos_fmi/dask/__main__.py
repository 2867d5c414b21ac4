"""`python -m gos_dask`: see the package's doc string and the README."""

import sys

from gos_dask import run

sys.exit(run())
