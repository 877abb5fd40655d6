"""Simulated gelatin phantom."""
