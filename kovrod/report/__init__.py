"""Reports and their renderers (text, JSON, LaTeX); knows nothing of the paper."""

from kovrod.report.model import Equation, Query, Report, Step, Table

__all__ = ["Equation", "Query", "Report", "Step", "Table"]
