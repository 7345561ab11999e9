"""One module per ``sesn`` subcommand (see sesn.cli)."""
