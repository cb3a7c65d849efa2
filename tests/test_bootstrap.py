"""tools/bootstrap.py: uv installs environment.txt from where pip's configuration says
packages come from, and the pin it installs is environment.txt's."""
import json
import subprocess
import sys
from pathlib import Path

import bootstrap  # tools/

REPO = Path(__file__).resolve().parent.parent


def test_pip_settings_become_uv_options():
    args, env = bootstrap.uv_arguments({
        "index-url": ["https://mirror.example/simple"],
        "extra-index-url": ["file:///a/simple", "file:///b/simple"],
        "find-links": ["/opt/wheels"], "constraint": ["/etc/c.txt"],
        "cert": ["/etc/ca.crt"], "default-timeout": ["180"]})
    assert args == ["--index-strategy", "unsafe-best-match",
                    "--index-url", "https://mirror.example/simple",
                    "--extra-index-url", "file:///a/simple",
                    "--extra-index-url", "file:///b/simple",
                    "--find-links", "/opt/wheels", "--constraint", "/etc/c.txt"]
    assert env == {"SSL_CERT_FILE": "/etc/ca.crt", "UV_HTTP_TIMEOUT": "180"}
    assert bootstrap.uv_arguments({"no-index": ["1"]})[0][-1] == "--no-index"


def test_a_pip_variable_wins_over_a_configuration_file(tmp_path):
    conf = tmp_path / "pip.conf"
    conf.write_text("[global]\nfind-links = /from/the/file\nindex-url = https://file/simple\n")
    env = {"PIP_CONFIG_FILE": str(conf), "PIP_FIND_LINKS": "/from/the/variable",
           "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c",
                          "import json, sys; sys.path.insert(0, 'tools'); import bootstrap; "
                          f"print(json.dumps(bootstrap.pip_settings({sys.executable!r})))"],
                         cwd=REPO, env=env, capture_output=True, text=True, check=True)
    settings = json.loads(out.stdout)
    assert settings["find-links"] == ["/from/the/variable"]
    assert settings["index-url"] == ["https://file/simple"]


def test_the_uv_pin_is_environment_txt_s():
    pin = bootstrap.pinned(REPO / "environment.txt", "uv")
    assert pin is not None and pin.startswith("uv==")
    installed = REPO / ".venv" / "bin" / "uv"
    if installed.exists():                    # the venv this run uses was made by it
        version = subprocess.run([str(installed), "--version"], capture_output=True,
                                 text=True, check=True).stdout.split()[1]
        assert pin == f"uv=={version}"
