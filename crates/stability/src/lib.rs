//! `stability`: the curve-squeal model (filled in by its issue).
