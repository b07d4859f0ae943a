"""python -m tirecasadi: the command line (tirecasadi/cli.py), as the `tirecasadi` script."""
import sys

from .cli import main

sys.exit(main())
