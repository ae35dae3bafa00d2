"""What a planner plans on, and is not itself a planner: the grid, a world (grid and checked
starts), the built-in worlds, map files, scenario files, map generators and atomic writes."""
