"""The ``intercept`` command line: subcommands driving the core, the engine and the front ends."""
