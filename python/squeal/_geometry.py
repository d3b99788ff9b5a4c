"""Rigid contact geometry (see squeal.contact)."""
