"""``python -m gasing``: the ``gasing`` command."""

import sys

from .cli import main

sys.exit(main())
