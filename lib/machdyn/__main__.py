"""``python -m machdyn`` — see :mod:`machdyn.cli`."""
from .cli import main

raise SystemExit(main())
