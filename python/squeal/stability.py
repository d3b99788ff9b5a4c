"""squeal.stability (filled in by its issue)."""
