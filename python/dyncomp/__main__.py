"""`python -m dyncomp ...`: the command line, for environments where the `dyncomp` script is not
on PATH."""

import sys

from dyncomp.cli import main

sys.exit(main())
