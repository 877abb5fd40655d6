"""Stereo needle tracking."""
