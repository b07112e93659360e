#!/usr/bin/env bash
# Installs what the glTF checks in tools/web need: Debian's chromium (and nodejs/npm when there is
# no node at all), then the pinned npm packages into tools/web/node_modules with `npm ci`.
# Does nothing (quickly) when all of it is already there. scripts/setup calls it.
set -euo pipefail
cd "$(dirname "$0")"

apt_missing=()
command -v chromium >/dev/null 2>&1 || [[ -x /usr/bin/chromium ]] || apt_missing+=(chromium)
if ! command -v node >/dev/null 2>&1; then
  apt_missing+=(nodejs)
fi
if ! command -v npm >/dev/null 2>&1; then
  apt_missing+=(npm)
fi

if ((${#apt_missing[@]})); then
  cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${apt_missing[*]}"
  if [[ $(id -u) -eq 0 ]]; then
    echo "tools/web/install.sh: installing ${apt_missing[*]}" >&2
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${apt_missing[@]}" >/dev/null
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    echo "tools/web/install.sh: installing ${apt_missing[*]} with sudo" >&2
    sudo apt-get update -qq
    sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${apt_missing[@]}" >/dev/null
  else
    echo "tools/web/install.sh: missing ${apt_missing[*]}; run as root:" >&2
    echo "  $cmd" >&2
    exit 1
  fi
fi

# npm ci wipes and reinstalls node_modules, so run it only when the tree is absent, older than the
# lock file, or was not finished (npm writes node_modules/.package-lock.json last).
stamp=node_modules/.package-lock.json
if [[ ! -f $stamp || package-lock.json -nt $stamp ]]; then
  echo "tools/web/install.sh: npm ci in $(pwd)" >&2
  npm ci --no-audit --no-fund --loglevel=error
  touch "$stamp"
fi
