"""The ``intercept`` command line: subcommands that drive the core, the engine and the front ends."""
