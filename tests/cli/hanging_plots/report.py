#!/usr/bin/env python3
"""A report script that never ends, and starts a child that does not either (cli:plot_timeout)."""
import subprocess
import time

subprocess.Popen(["sleep", "300"])
time.sleep(300)
