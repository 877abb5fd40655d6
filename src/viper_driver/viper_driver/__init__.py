"""Adept Viper S650 kinematics and simulated driver node."""
