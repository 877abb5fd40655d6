"""Hybrid needle steering control law (paper section III)."""
