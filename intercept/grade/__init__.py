"""``intercept grade``: every student's planner on hidden scenes, resumable, on Dask."""
