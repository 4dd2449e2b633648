#!/usr/bin/env bash
# The Debian package, installed in a throwaway root: cpack builds it from BUILD_DIR, dpkg-deb
# unpacks it into a scratch directory, and the three ways in run from there with nothing of the
# build tree on any path: the tool (reading the package's scenarios, not the source tree's), the
# Python module, and a plugin configured with find_package(aislebench). Its control file must
# declare the Debian dependencies. Usage: deb_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "deb_test: FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/out" >/dev/null) || fail "cpack -G DEB"
deb=$(ls "$work"/out/aislebench_*_amd64.deb) || fail "no aislebench_VERSION_amd64.deb"
depends=$(dpkg-deb -f "$deb" Depends)
for dep in python3-numpy libyaml-cpp-dev libompl-dev libosmesa6-dev libtbb libc6; do
  [[ "$depends" == *"$dep"* ]] || fail "Depends lacks $dep: $depends"
done
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/aislebench ./usr/lib/python3/dist-packages/aislebench/__init__.py \
  ./usr/share/aislebench/scenarios/ci.yaml ./usr/lib/cmake/aislebench/aislebenchConfig.cmake \
  ./usr/include/aislebench/robot/api/plugin_api.hpp; do
  grep -q " $f\$" <<<"$contents" || fail "the package lacks $f"
done
grep -q "usr/lib/python3/dist-packages/_aislebench.*\.so" <<<"$contents" || fail "no _aislebench"

root="$work/root"
dpkg-deb -x "$deb" "$root"
# A scenario only the package's copy has: the tool and the module must read it from there.
printf 'base: umbmark.yaml\nname: packaged-only\n' >"$root/usr/share/aislebench/scenarios/packaged-only.yaml"
# The tool started from PATH, as apt's /usr/bin/aislebench is.
clean=(env -i HOME="$work" PATH="$root/usr/bin:/usr/bin:/bin" LANG=C.UTF-8)
cd "$work"
"${clean[@]}" aislebench list scenarios | grep -q '^packaged-only ' ||
  fail "the installed tool does not list the package's scenarios"
"${clean[@]}" aislebench run packaged-only -n 1 --episode 0 \
  --set sim.max_time_s=2 -o tool.csv 2>/dev/null || fail "aislebench run"
[ "$(wc -l <tool.csv)" -eq 2 ] || fail "aislebench run wrote no row"

# The module from the unpacked dist-packages (apt's /usr/lib/python3/dist-packages is on
# python3's path; in a throwaway root the directory is named instead).
"${clean[@]}" PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import aislebench, sys
assert aislebench.__file__.startswith('$root'), aislebench.__file__
rows = aislebench.run('packaged-only', episodes=1, set={'sim.max_time_s': 2})
assert len(rows) == 1, rows
print('python ok')" | grep -q 'python ok' || fail "import aislebench"

# A plugin against the unpacked CMake package; its CMakeLists sets no C++ standard.
"${clean[@]}" cmake -S "$src/examples/pid_controller" -B pid -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$root/usr" >/dev/null || fail "find_package(aislebench)"
"${clean[@]}" cmake --build pid >/dev/null || fail "building the plugin"
"${clean[@]}" aislebench run reference-waypoints -n 1 --episode 0 \
  --set sim.max_time_s=2 --plugin pid/libpid_controller.so --set control.controller=my_pid \
  -o pid.csv 2>/dev/null || fail "running the plugin"
echo "deb_test: ok: $(basename "$deb"): tool, Python module and plugin from the unpacked package"
