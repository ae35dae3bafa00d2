"""Data files both front ends and the lessons read (a package only so that an installed copy
ships them): ``palette.toml``, the one palette of Intercept."""
