"""squeal.wheel (filled in by its issue)."""
