"""The paper's printed claims and the audit of each against its derivation."""
