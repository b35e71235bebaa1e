"""Test support: small fixture networks and scripted drivers for real SUMO runs in tests."""
