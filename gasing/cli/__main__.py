"""``python -m gasing.cli``: the ``gasing`` command."""

import sys

from . import main

sys.exit(main())
