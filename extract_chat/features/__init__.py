"""Feature templates (data in templates/*.toml) and the features generated per scene."""
