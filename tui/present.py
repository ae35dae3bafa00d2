"""Projector mode of the terminal app (``--present``): what changes for a class.

A terminal cannot choose its font size (in the browser, ``intercept serve --present`` links to a
page with a large font); the app makes the most of what it can set: a light, high-contrast
theme, every cell two characters wide and one line high, and slower play.
"""

PRESENT_THEME = "textual-light"
PRESENT_MAGNIFY = 2
#: The browser page's font size for ``intercept serve --present`` (textual-serve's default: 16).
PRESENT_FONT_SIZE = 28
