"""The Textual front end: terminal app and browser server, on the UI-free engine."""
