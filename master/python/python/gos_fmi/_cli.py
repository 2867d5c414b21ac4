"""The `gos-master` console script: the master's whole command line, in-process."""

import sys


def main() -> None:
    from gos_fmi import _native

    sys.exit(_native.cli_main(["gos-master", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
