"""The analyses: each takes a model (or its parameters) and returns results."""
