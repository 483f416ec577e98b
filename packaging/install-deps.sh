#!/usr/bin/env bash
# Installs, non-interactively and idempotently, the Debian 12 packages Intentscope
# needs to build, test and run. Only missing packages are installed, and
# `apt-get update` runs only when something is missing, so a second run is quick.
#
#   packaging/install-deps.sh          build + test + run dependencies
#   packaging/install-deps.sh --dev    also the tools that regenerate test data
#                                      (MetaPost for the Hobby-spline references)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev libqt6opengl6-dev qt6-svg-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6svg6
  libassimp-dev
  libgl-dev libglx-mesa0 libgl1-mesa-dri mesa-utils
  xvfb xauth
  fonts-dejavu-core
  poppler-utils  # pdftotext, pdfinfo: the tests read exported PDF figures back
  fonts-noto-cjk qt6-translations-l10n  # Japanese glyphs; Qt's own dialogs in German and Japanese
  clang libclang-rt-14-dev clang-format
  dpkg-dev file lintian appstream desktop-file-utils help2man librsvg2-bin  # make package, .ci/stage-30-package
)
if [[ "${1:-}" == "--dev" ]]; then
  packages+=(texlive-metapost)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
