"""Intercept's pure core: grid, events, the planner protocol, planners and target policies.

Nothing in this package imports a UI library, sleeps, prints or draws.
"""
