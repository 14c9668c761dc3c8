"""``python -m prebook_sumo`` = the ``prebook-sumo`` command."""

import sys

from prebook_sumo.cli.main import main

sys.exit(main())
