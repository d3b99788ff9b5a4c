//! mechanics (filled in by its issue).
