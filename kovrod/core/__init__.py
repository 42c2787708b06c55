"""The core layer: symbols, the one parser of user numbers and expressions, polynomials, System, Check, frames."""
