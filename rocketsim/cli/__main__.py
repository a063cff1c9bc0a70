"""``python -m rocketsim.cli``: the same as the ``rocketsim`` command."""

from rocketsim.cli.main import main

main()
