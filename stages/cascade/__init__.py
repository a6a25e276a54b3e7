"""Seed 002: Viola-Jones vehicle detection with active learning, LK tracking, pinhole distance (Narayanan 2013)."""
