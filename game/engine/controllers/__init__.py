"""One controller per mode, shared by both front ends (see base.py)."""
