#!/usr/bin/env bash
# Installs every Debian 12 package alphred needs, and the test-side MCAP reader from the npm
# registry (tests/record/mcap_reader: @mcap/core and fzstd at the versions of its
# package-lock.json). Idempotent and non-interactive.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libmujoco-dev libqhull-dev
  coinor-libipopt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libegl-dev libgl-dev libglfw3-dev
  libzstd-dev
  ffmpeg gnuplot-nox python3
  slurm-wlm munge   # `alphred sweep --executor slurm` and its single-node test (docs/sweeps.md)
  xvfb x11-apps tmux   # the viewer test under Xvfb (xwd screenshots), the keyboard teleop test in tmux
)
# Node.js and npm run the MCAP reader test; a Node.js already installed (with its own npm)
# is used as it is.
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The MCAP reference reader for tests/record: npm ci installs exactly the lock file's
# versions; skipped when they are installed already.
reader=tests/record/mcap_reader
installed() {
  node -e '
    const lock = require("./package-lock.json").packages;
    for (const [path, p] of Object.entries(lock)) {
      if (!path) continue;
      const have = require("./" + path + "/package.json").version;
      if (have !== p.version) process.exit(1);
    }' 2>/dev/null
}
if (cd "$reader" && installed); then
  echo "setup: $reader: npm packages present"
else
  echo "setup: $reader: npm ci"
  (cd "$reader" && npm ci --no-audit --no-fund --loglevel=error)
fi
echo "setup: done"
