#!/usr/bin/env bash
# Installs the Debian 12 packages FluidBed needs, only those missing. Run as root (or with sudo).
set -euo pipefail

packages=(
  cmake ninja-build g++ ccache pkg-config clang-format
  libtomlplusplus-dev libcli11-dev libeigen3-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev
  # rendering and export (render/): VTK 9.1, headless GL through OSMesa and EGL (Mesa llvmpipe)
  libvtk9-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # the interactive application (app/ui): Dear ImGui 1.86 + GLFW
  libimgui-dev libstb-dev libglfw3-dev
  # movies, the UI smoke test under a virtual X server (xauth: xvfb-run needs it), screenshots
  ffmpeg xvfb xauth x11-apps imagemagick
  # the UI's font, legible on a projector (DejaVu Sans)
  fonts-dejavu-core
  # the experiments and the precision study over MPI ranks (app/cluster; mpirun)
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then sudo_cmd=(sudo); else
    echo "setup: missing packages (${missing[*]}) and not root; run as root or install them" >&2
    exit 1
  fi
fi
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
# Never remove a package of the user's to make room: ask apt first what it would remove.
removals=$("${sudo_cmd[@]}" apt-get install -s --no-install-recommends "${missing[@]}" 2>/dev/null |
  awk '/^Remv/ {print $2}' | tr '\n' ' ')
if [ -n "$removals" ]; then
  echo "setup: installing ${missing[*]} would remove: $removals; nothing was changed." >&2
  if [[ "$removals" == *paraview* ]]; then
    cat >&2 <<'MSG'
setup: Debian 12's ParaView (python3-paraview) conflicts with python3-vtk9, which libvtk9-dev (the
VTK headers FluidBed builds against) needs. To have both on this machine, either
  - build FluidBed's .deb on another Debian 12 machine (or a container) and install it here: it
    needs only the VTK runtime (libvtk9.1), which coexists with ParaView:
      cmake --preset package && cmake --build --preset package && (cd build/package && cpack -G DEB)
      apt install ./build/package/fluidbed_*_amd64.deb
  - or remove Debian's ParaView yourself and use ParaView's own binaries (paraview.org), which do
    not conflict.
MSG
  fi
  exit 1
fi
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-remove \
  --no-install-recommends "${missing[@]}"
