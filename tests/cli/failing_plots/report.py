#!/usr/bin/env python3
"""A report script that fails as one on a machine without matplotlib does (cli:report_not_made)."""
import matplotlib_is_not_installed  # noqa: F401
