#!/usr/bin/env bash
# Install the Mesa libraries MuJoCo needs to render headless (EGL, OSMesa fallback),
# only when they are missing. Needs root (apt-get); prints what it does.
set -euo pipefail
missing=()
ldconfig -p | grep -q 'libEGL.so.1' || missing+=(libegl1)
ldconfig -p | grep -q 'libEGL_mesa.so.0' || missing+=(libegl-mesa0)
ldconfig -p | grep -q 'libOSMesa.so' || missing+=(libosmesa6)
[ -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ] || ls /usr/lib/*/dri/*swrast* >/dev/null 2>&1 || missing+=(libgl1-mesa-dri)
ldconfig -p | grep -q 'libGL.so.1' || missing+=(libgl1)
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "sysdeps: installing ${missing[*]} (Mesa, for headless MuJoCo rendering)"
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
