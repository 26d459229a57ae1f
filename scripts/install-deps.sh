#!/usr/bin/env bash
# Installs every Debian package that stratagem's build, tests and demo need.
# Idempotent: quiet when everything is there; runs apt-get update only when something is missing,
# and npm ci (the viewer's scripts) only when viewer/web/package-lock.json is newer than its install.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config          # toolchain
  libeigen3-dev                             # core: poses, linear algebra
  libyaml-cpp-dev                           # strategy, robot and scene files
  nlohmann-json3-dev                        # JSON output
  libcli11-dev libfmt-dev libspdlog-dev     # command line, formatting, logging
  libboost-dev                              # learn-eval: Clopper–Pearson bounds (Boost.Math)
  libgtest-dev libgmock-dev                 # tests
  libbenchmark-dev                          # micro-benchmarks
  libz3-dev                                 # a second oracle in the temporal tests
  liburdfdom-dev                            # robot: URDF parsing
  libfcl-dev libassimp-dev                  # robot: collision checking, STL/DAE meshes
  libompl-dev                               # planning: baselines (projected RRTConnect), GNAT nearest neighbours
  liborocos-kdl-dev                         # robot: the kinematics oracle of the tests
  dart-doc                                  # third-party test robots (Barrett WAM, KUKA KR5)
  graphviz                                  # `stratagem dot -o FILE.svg`
  clang libclang-rt-14-dev                  # scripts/fuzz.sh: clang with libFuzzer, ASan and UBSan runtimes
  libmujoco-dev libqhull-dev                # execution: MuJoCo 2.2 (its CMake target needs qhull)
  python3 python3-dev pybind11-dev          # the Python module (import stratagem)
  python3-numpy python3-pytest              # its arrays and its tests
  python3-matplotlib                        # examples/python: plots
  chromium                                  # the viewer's page tests (headless, SwiftShader WebGL)
)
# The viewer's scripts come from npm (viewer/web/package-lock.json): node and npm, unless there.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  ((EUID == 0)) || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

# The viewer's npm packages, exactly as the lockfile pins them (again only when it changed).
web=$(cd "$(dirname "$0")/../viewer/web" && pwd)
if [[ ! $web/node_modules/.package-lock.json -nt $web/package-lock.json ]]; then
  echo "install-deps: npm ci in viewer/web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
