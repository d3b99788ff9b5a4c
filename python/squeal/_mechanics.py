"""Contact mechanics (see squeal.contact)."""
