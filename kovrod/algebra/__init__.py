"""Exact algebra on python-flint: linear algebra over polynomial rings, modular filters, elimination."""
