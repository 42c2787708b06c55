"""The models: the static and dynamic Kirchhoff rod from the vector form, the Lie-Poisson structure, rigid bodies and the analogy, cross-sections."""
