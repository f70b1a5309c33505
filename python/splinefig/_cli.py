"""The ``splinefig`` command of the wheel: the same program as the Rust binary."""

import sys

from . import _splinefig


def main() -> None:
    """Runs ``splinefig`` with this process's arguments and exits with its status."""
    sys.stdout.flush()
    sys.exit(_splinefig.main(["splinefig", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
