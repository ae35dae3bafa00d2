"""The episode engine: course rules, clocks, history and the overlay, free of any UI library.

Both front ends (game.desktop with pygame, tui with Textual) drive this package.
"""
