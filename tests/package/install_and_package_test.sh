#!/usr/bin/env bash
# Installs Intent the two ways a user would and renders the shipped demo with the installed
# binary, from a folder outside both the source and the build tree:
#   1. cmake --install BUILD --prefix P       ->  P/bin/intent render P/share/intent/assets/tasks/demo.yaml
#   2. cpack -G DEB                            ->  the .deb's dependencies and contents, then the
#                                                 packaged binary unpacked into a scratch root
# Usage: install_and_package_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
unset INTENT_DATA_DIR INTENT_SHADER_DIR

render_demo() {  # render_demo ROOT: the demo's first frame, small, with ROOT's binary and data
  local root=$1 out=$2
  (cd "$scratch" && "$root/bin/intent" render "$root/share/intent/assets/tasks/demo.yaml" -o "$out" \
     --rest --size 320x180 --quiet)
  local frames
  frames=$(find "$out" -name '*.png' | wc -l)
  if [ "$frames" -ne 1 ]; then echo "FAIL: $root rendered $frames frames, expected 1"; exit 1; fi
}

# 1. cmake --install
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
for f in bin/intent share/intent/shaders share/intent/assets/tasks/demo.yaml \
         share/intent/assets/human/human.glb share/intent/assets/props/glasses.grasps.yaml; do
  [ -e "$scratch/prefix/$f" ] || { echo "FAIL: install lacks $f"; exit 1; }
done
[ ! -e "$scratch/prefix/share/intent/assets/src" ] || { echo "FAIL: the asset generators were installed"; exit 1; }
data=$(cd / && "$scratch/prefix/bin/intent" --version -v 2>&1 | sed -n 's/^data: //p')
[ "$data" = "$scratch/prefix/share/intent" ] || { echo "FAIL: the installed intent reads data from '$data'"; exit 1; }
render_demo "$scratch/prefix" "$scratch/frames-install"
echo "install: ok"

# 2. the Debian package
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/package" >/dev/null)
deb=$(find "$scratch/package" -maxdepth 1 -name '*.deb' | head -n 1)
[ -n "$deb" ] || { echo "FAIL: cpack made no .deb"; exit 1; }
depends=$(dpkg-deb --field "$deb" Depends)
echo "Depends: $depends"
# Every shared library the binary needs must come from a package the .deb depends on, and the
# run-time pieces it loads or runs without linking them (Mesa's EGL and drivers, ffmpeg) too.
required="libgl1-mesa-dri libegl-mesa0 ffmpeg"
cache=$(ldconfig -p)
for library in $(objdump -p "$build/intent" | awk '/NEEDED/ {print $2}'); do
  path=$(awk -v lib="$library" '$1 == lib {print $NF}' <<<"$cache" | head -n 1)
  [ -n "$path" ] || { echo "FAIL: $library (needed by intent) is not installed here"; exit 1; }
  owner=$( (dpkg -S "$(readlink -f "$path")" 2>/dev/null || dpkg -S "$path" 2>/dev/null || true) | cut -d: -f1 | head -n 1)
  [ -n "$owner" ] && required="$required $owner"
done
for dependency in $required; do
  case " ${depends//,/ } " in *" $dependency "*) ;; *) echo "FAIL: the package does not depend on $dependency"; exit 1;; esac
done
echo "every needed library's package is a dependency: $required"
dpkg-deb --contents "$deb" > "$scratch/contents.txt"
grep -q '\./usr/bin/intent$' "$scratch/contents.txt" || { echo "FAIL: no /usr/bin/intent in the package"; exit 1; }
dpkg-deb -x "$deb" "$scratch/root"
render_demo "$scratch/root/usr" "$scratch/frames-deb"
echo "package: ok ($(basename "$deb"))"
