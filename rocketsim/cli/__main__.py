"""``python -m rocketsim.cli``: the same as the ``rocketsim`` command."""

from rocketsim.cli.entry import main

main()
