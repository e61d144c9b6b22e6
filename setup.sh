#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), builds hybridcat and runs either its main job
# or its whole test suite. Run as root on a fresh machine, or as a user with the packages.
#
#   ./setup.sh main    build, then run the sorting scenario (the paper's main evaluation)
#   ./setup.sh test    build, then run every test: release (with the Python module's), ASan+UBSan
#                      (clang), the fuzzers for a bounded time, installed-package consumer in C++
#                      and Python, the documents' transcripts, the source format and clang-tidy
set -euo pipefail

mode="${1:-main}"
case "$mode" in
  main | test) ;;
  *)
    echo "usage: $0 main|test" >&2
    exit 2
    ;;
esac
cd "$(dirname "$0")"
jobs="$(nproc)"

packages=(cmake g++ make pkg-config libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
          libsqlite3-dev libopencv-dev libcpp-httplib-dev gnuplot-nox graphviz python3
          python3-dev pybind11-dev python3-numpy)
if [[ "$mode" == test ]]; then
  packages+=(clang-format clang-tidy clang libclang-rt-14-dev chromium chromium-driver
             python3-selenium python3-pytest python3-mypy python3-matplotlib)
fi
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ "$(id -u)" != 0 ]]; then
    echo "setup: run as root, or install these packages first" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build() {  # build <dir> <cmake args...>
  local dir="$1"
  shift
  cmake -S . -B "$dir" -DHYBRIDCAT_WERROR=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

# Debian's Python, which has Debian's selenium, whatever else is first on the PATH.
python=(-DPython3_EXECUTABLE=/usr/bin/python3)
if [[ "$mode" == test ]]; then python+=(-DHYBRIDCAT_REQUIRE_BROWSER_TESTS=ON); fi
release=(-DCMAKE_BUILD_TYPE=Release)
# The tests need the Python module: without pybind11 the configure step fails instead of leaving it out.
if [[ "$mode" == test ]]; then release+=(-DHYBRIDCAT_BUILD_PYTHON=ON); fi
build build "${release[@]}" "${python[@]}"

if [[ "$mode" == main ]]; then
  ./build/tools/hybridcat/hybridcat sort --variant exact
  exit 0
fi

echo "== tests (release)" >&2
ctest --test-dir build --output-on-failure --timeout 600 -j "$jobs"

echo "== tests (AddressSanitizer + UndefinedBehaviorSanitizer, clang)" >&2
# One clang build for the sanitized tests and the fuzzers (HYBRIDCAT_FUZZ adds libFuzzer's
# coverage instrumentation to the sanitizers).
build build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHYBRIDCAT_SANITIZE=ON -DHYBRIDCAT_FUZZ=ON -DHYBRIDCAT_BUILD_BENCHMARKS=OFF \
  -DHYBRIDCAT_BUILD_EXAMPLES=OFF "${python[@]}"
# The architecture probes check include paths, not code, and the page's test checks the page:
# the release run has done both. So has it the 210 stops and restarts of one stream session,
# which under the sanitizers are three minutes of process start-up.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize --output-on-failure --timeout 900 -j "$jobs" \
  -LE "architecture|browser" -E "ARestartedStreamSessionStoresEveryRowOnce"

echo "== fuzzing (libFuzzer, ASan + UBSan): fuzz/ci_runs executions per harness" >&2
fuzz/run.sh build-sanitize ci

echo "== installed package consumer" >&2
rm -rf build/install build/consumer
cmake --install build --prefix build/install >/dev/null
cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/consumer -j "$jobs"
./build/consumer/consumer
./build/consumer/learner_only
# The Python package where `cmake --install` put it, and its tests run against that copy.
site="$(sed -n 's/^HYBRIDCAT_PYTHON_INSTALL_DIR:[A-Z]*=//p' build/CMakeCache.txt)"
PYTHONPATH="$PWD/build/install/$site" /usr/bin/python3 -c \
  "import hybridcat; assert hybridcat.__file__.startswith('$PWD/build/install/'); print('hybridcat', hybridcat.__version__, 'installed')"
PYTHONPATH="$PWD/build/install/$site" PYTHONDONTWRITEBYTECODE=1 HYBRIDCAT_CLI="$PWD/build/tools/hybridcat/hybridcat" \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests

echo "== benchmarks build and run once" >&2
# Without the 10,000-category case: building its graph takes minutes and 8 GiB (docs/results.md).
./build/bench/learner_benchmark --benchmark_min_time=0.01 --benchmark_filter=-categories:10000 \
  >/dev/null
./build/bench/store_benchmark --benchmark_min_time=0.01 --benchmark_filter=-categories:10000 \
  >/dev/null
./build/bench/sort_benchmark --benchmark_min_time=0.01 >/dev/null
./build/bench/perception_benchmark --benchmark_min_time=0.01 >/dev/null

echo "== source format" >&2
git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

echo "== clang-tidy (.clang-tidy) over the library, the tool and the Python module" >&2
# -Wno-error: the compiler's own warnings are GCC's to report (with -Werror, above); clang-tidy
# reports the checks of .clang-tidy.
if ! run-clang-tidy -p build -j "$jobs" -quiet -extra-arg=-Wno-error "$PWD/(src|tools|python/src)/" \
  >build/clang-tidy.log 2>&1; then
  grep -E "(warning|error):" build/clang-tidy.log | sort -u >&2 || cat build/clang-tidy.log >&2
  exit 1
fi
echo "setup: all tests passed" >&2
