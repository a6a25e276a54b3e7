"""`replay run --serve-web` serves this machine only by default: the web viewer and the gRPC server
answer on 127.0.0.1 and refuse connections on the machine's other addresses."""

from __future__ import annotations

import ipaddress
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import psutil
import pytest

from tests.conftest import ROOT

DRIVE = ROOT / "recordings" / "synth_foggy.mcap"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _other_address() -> str | None:
    """An IPv4 address of this machine other than loopback, or None."""
    for addresses in psutil.net_if_addrs().values():
        for address in addresses:
            if address.family == socket.AF_INET and not ipaddress.ip_address(address.address).is_loopback:
                return str(address.address)
    try:
        name = socket.gethostbyname(socket.gethostname())
    except OSError:
        return None
    return None if ipaddress.ip_address(name).is_loopback else name


def _http_status(url: str) -> int | None:
    try:
        with urllib.request.urlopen(url, timeout=5) as response:
            return int(response.status)
    except (urllib.error.URLError, OSError):
        return None


def _wait_for_page(process: subprocess.Popen[str], url: str, timeout: float = 180) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and process.poll() is None:
        if _http_status(url) == 200:
            return
        time.sleep(0.2)
    pytest.fail(f"no web viewer at {url} (exit code {process.poll()})")


def _refused(address: str, port: int) -> bool:
    try:
        with socket.create_connection((address, port), timeout=3):
            return False
    except OSError:
        return True


def test_serve_web_is_served_on_loopback_only(tmp_path: Path) -> None:
    other = _other_address()
    if other is None:
        pytest.skip("this machine has no address but loopback")
    grpc_port, web_port = _free_port(), _free_port()
    out = tmp_path / "served.rrd"
    command = [sys.executable, "-m", "replay", "run", str(DRIVE), "--variant", "original", "--frames", "0:5"]
    serve = ["--serve-web", "--port", str(grpc_port), "--web-port", str(web_port), "--no-progress"]
    process = subprocess.Popen(
        [*command, *serve, "-o", str(out)], cwd=ROOT, stderr=subprocess.PIPE, text=True
    )
    children: list[psutil.Process] = []
    assert process.stderr is not None
    try:
        seen = []
        for line in process.stderr:  # the run's summary, then "serving ...": the run is done
            seen.append(line)
            if line.startswith("serving"):
                break
        _wait_for_page(process, f"http://127.0.0.1:{web_port}/")
        children = psutil.Process(process.pid).children(recursive=True)
        assert not _refused("127.0.0.1", grpc_port)
        assert _refused(other, web_port), f"the web viewer answers on {other}:{web_port}"
        assert _refused(other, grpc_port), f"the gRPC server answers on {other}:{grpc_port}"
        process.send_signal(signal.SIGINT)
        _, rest = process.communicate(timeout=60)
        stderr = "".join(seen) + rest
    finally:
        if process.poll() is None:
            process.kill()
            process.communicate()
    assert process.returncode == 0, stderr
    assert f"http://127.0.0.1:{web_port}/?url=rerun+http://127.0.0.1:{grpc_port}/proxy" in stderr
    # The web viewer's server went with it: nothing is left running or listening.
    _, alive = psutil.wait_procs(children, timeout=30)
    assert not alive, alive
    assert _refused("127.0.0.1", web_port) and _refused("127.0.0.1", grpc_port)
