"""The pygame front end: edit a world, watch the planner search, evade it or race it."""
