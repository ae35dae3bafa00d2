"""One small controller per mode: Edit, Watch, Evade, Race."""
