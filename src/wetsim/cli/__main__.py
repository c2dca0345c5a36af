"""``python -m wetsim.cli``: the wetsim command (:func:`wetsim.cli.main.main`)."""

from wetsim.cli.main import main

raise SystemExit(main())
