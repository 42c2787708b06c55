"""The paper's routes: one module per deriving module, each with ``audit_rows() -> list[Row]`` (the claims of :data:`kovrod.paper.audit.SOURCES`)."""
