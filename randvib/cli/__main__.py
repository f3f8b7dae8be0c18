"""``python -m randvib.cli``."""

import sys

from . import main

sys.exit(main())
