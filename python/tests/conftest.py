"""Shared fixtures: the `sotp` CLI built by the same build (ctest passes SOTP_CLI) and the
source tree (SOTP_SOURCE_DIR), so that the bindings are compared with the CLI's own output."""

import json
import os
import subprocess

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set: run the suite through ctest (python/tests)")
    return value


@pytest.fixture(scope="session")
def cli():
    path = _env("SOTP_CLI")

    def run(*args, check=True):
        p = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"sotp {' '.join(map(str, args))} exited {p.returncode}:\n"
                                 f"{p.stdout}\n{p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args: json.loads(cli(*args).stdout)


@pytest.fixture(scope="session")
def source_dir():
    return _env("SOTP_SOURCE_DIR")
