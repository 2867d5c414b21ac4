"""`python -m gos_fmi.dask`: see the package's doc string and the README."""

import sys

from gos_fmi.dask import run

sys.exit(run())
