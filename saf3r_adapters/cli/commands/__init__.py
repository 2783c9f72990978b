"""Subcommands of the saf3r CLI (discovered by saf3r_adapters.cli)."""
