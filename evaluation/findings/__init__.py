"""The project's answer: every finding with its source and computed verdict (docs/findings.md, the README's Findings)."""
