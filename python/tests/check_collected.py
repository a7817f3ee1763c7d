"""Fails unless pytest collects at least MIN tests from DIR (guards against a suite that
silently shrinks, e.g. a test file that stopped being collected). Usage: DIR MIN."""

import subprocess
import sys

directory, minimum = sys.argv[1], int(sys.argv[2])
p = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p",
                    "no:cacheprovider", directory], capture_output=True, text=True)
print(p.stdout[-2000:], p.stderr[-2000:])
count = sum(1 for line in p.stdout.splitlines() if "::" in line)
if p.returncode != 0 or count < minimum:
    sys.exit(f"pytest collected {count} test(s) from {directory} (exit {p.returncode}); "
             f"expected at least {minimum}")
print(f"collected {count} tests (>= {minimum})")
