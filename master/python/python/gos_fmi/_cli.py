"""The `gos-master` console script: the master's whole command line, in-process, with the
package's systems as the experiments' default `--systems`."""

import os
import pathlib
import sys


def main() -> None:
    from gos_fmi import _native

    systems = pathlib.Path(__file__).resolve().parent / "data" / "ssp"
    os.environ.setdefault("GOS_SYSTEMS", str(systems))
    sys.exit(_native.cli_main(["gos-master", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
