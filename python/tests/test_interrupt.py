"""Ctrl-C: SIGINT sent to a process in the middle of a long solve raises KeyboardInterrupt
promptly, and the process can solve again afterwards (the GIL is released during the solve,
and the solvers poll Python's signal handlers between iterations)."""

import os
import signal
import subprocess
import sys
import time

import pytest

import sotp

HERE = os.path.dirname(os.path.abspath(__file__))


@pytest.mark.parametrize("kind", ["builtin", "python", "plan"])
def test_sigint_interrupts_a_long_solve(kind):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(sotp.__file__)))
    p = subprocess.Popen([sys.executable, os.path.join(HERE, "interrupt_child.py"), kind],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=HERE,
                         env=env)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.5)  # inside the solve by now
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, (out, err)
    assert "interrupted after" in out and "after: solved" in out, out
    # Interrupted inside the solve (started well after the imports), and promptly.
    assert float(out.split("interrupted after ")[1].split()[0]) >= 1.0, out
    # The latency from the signal to the KeyboardInterrupt in the child (not to its exit, which
    # includes the solve after it). The solvers poll between iterations, so it is bounded by the
    # longest stretch between two polls: well under 10 s in Release, 29.6 s in the cart-pole case
    # under ASan + UBSan (make sanitize sets SOTP_SANITIZED).
    latency = float(out.split(" s at ")[1].split()[0]) - sent
    bound = 60.0 if os.environ.get("SOTP_SANITIZED") else 10.0
    assert 0.0 <= latency < bound, (latency, out)
