"""Differential Galois tools: Kimura's theorem and Kovacic's algorithm."""
