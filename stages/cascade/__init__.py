"""Seed 002: Viola-Jones vehicle detection by active learning, LK tracking, pinhole distance.

Narayanan, "Vision Based Robust Vehicle Detection and Tracking via Active Learning", U. Florida 2013.
"""
