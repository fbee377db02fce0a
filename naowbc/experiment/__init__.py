"""Experiments: scenario files, runs, metrics, recordings and results."""
