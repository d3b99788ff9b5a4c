"""squeal.curving (filled in by its issue)."""
