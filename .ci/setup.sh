#!/usr/bin/env bash
# Installs what c30lab needs on a fresh Debian 12 machine, only what is missing.
# Idempotent: a second run installs nothing and only re-checks.
set -euo pipefail
cd "$(dirname "$0")/.."

apt_packages=(cmake ninja-build g++ catch2 libcli11-dev libeigen3-dev libbenchmark-dev python3-venv libtomlplusplus-dev nlohmann-json3-dev zlib1g-dev libssl-dev)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The project venv: the machine's python3 may be a pyenv build that cannot import Debian's python3-*.
py=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  "$py" -m venv .venv
fi
req=host/python/requirements.txt
stamp=.venv/.requirements.sha
want=$(sha256sum "$req" | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "setup: installing Python packages from $req"
  .venv/bin/python -m pip install -q --disable-pip-version-check -r "$req"
  echo "$want" > "$stamp"
fi

# The c30lab Python package with its compiled c30lab._emu (pyproject.toml, docs/python.md),
# rebuilt in build/python only when a source it is built from changed.
pkg_stamp=.venv/.c30lab-package.sha
pkg_want=$( { find pyproject.toml CMakeLists.txt emu host firmware/include firmware/controllers firmware/CMakeLists.txt \
  -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' -o -name '*.py' -o -name CMakeLists.txt \
  -o -name pyproject.toml -o -name '*.dbc' \) -not -path '*/__pycache__/*' -print0 | sort -z | xargs -0 sha256sum;
  .venv/bin/python --version; } | sha256sum | cut -d' ' -f1)
if [ ! -f "$pkg_stamp" ] || [ "$(cat "$pkg_stamp")" != "$pkg_want" ]; then
  echo "setup: building and installing the c30lab Python package (pip install .)"
  CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
    .venv/bin/python -m pip install -q --disable-pip-version-check --no-build-isolation .
  echo "$pkg_want" > "$pkg_stamp"
fi
