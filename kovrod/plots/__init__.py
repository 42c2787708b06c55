"""Matplotlib figures (optional extra ``plot``); one module per topic.

matplotlib is imported inside the plotting functions only, so the symbolic
core never needs it.
"""
