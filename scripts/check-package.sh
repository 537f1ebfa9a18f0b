#!/usr/bin/env bash
# check-package.sh DEB: installs the Debian package with apt on this (fresh) machine and
# checks what it gives: the two programs, the plugins they find, the desktop file, icon,
# MIME types and man pages, a headless run and a capture of the window under Xvfb, and the
# plugin SDK: with the build tools installed, the example plugins shipped in the package
# are built against it and run (check-sdk.sh, beside this script); then removes it and
# checks that it is gone. Run as root; CI runs it in a fresh root.
set -euo pipefail
deb=$(realpath "$1")
check_sdk=$(dirname "$(realpath "${BASH_SOURCE[0]}")")/check-sdk.sh
fail() {
    echo "check-package: $*" >&2
    exit 1
}
export DEBIAN_FRONTEND=noninteractive
echo "check-package: $(basename "$deb"), $(du -h "$deb" | cut -f1)"
echo "check-package: Depends: $(dpkg-deb -f "$deb" Depends)"
echo "check-package: Recommends: $(dpkg-deb -f "$deb" Recommends)"
apt-get update -q >/dev/null
apt-get install -y -q "$deb" xvfb xauth >/tmp/check-package-apt.log 2>&1 ||
    { tail -20 /tmp/check-package-apt.log >&2; fail "apt-get install failed"; }

for f in /usr/bin/telar /usr/bin/telar-cli; do
    [ -x "$f" ] || fail "$f is missing"
done
for f in /usr/share/applications/org.telar.Telar.desktop \
    /usr/share/icons/hicolor/scalable/apps/telar.svg \
    /usr/share/icons/hicolor/256x256/apps/telar.png \
    /usr/share/mime/packages/org.telar.Telar.xml \
    /usr/share/man/man1/telar.1.gz /usr/share/man/man1/telar-cli.1.gz \
    /usr/include/telar/sdk/ScenePlugin.h /usr/include/telar/params/ParamSchema.h \
    /usr/include/telar/util/Result.h /usr/lib/cmake/Telar/TelarConfig.cmake \
    /usr/lib/cmake/Telar/TelarPlugin.cmake /usr/share/doc/telar/plugin-sdk.md \
    /usr/share/doc/telar/examples/banner-vortex.telar; do
    [ -s "$f" ] || fail "$f is missing"
done
# shared-mime-info (a Recommends) compiles the types through its dpkg trigger.
if command -v update-mime-database >/dev/null; then
    for t in x-telar-scene x-telar-recording; do
        [ -f /usr/share/mime/application/$t.xml ] || fail "MIME type application/$t not registered"
    done
fi
grep -q '^MimeType=application/x-telar-scene;application/x-telar-recording;' \
    /usr/share/applications/org.telar.Telar.desktop || fail "desktop file lacks the MIME types"

telar-cli --version
telar --version
plugins=$(telar-cli plugins)
echo "$plugins"
scenes=$(sed -n 's/^scenes (\([0-9]*\)):$/\1/p' <<<"$plugins")
forces=$(sed -n 's/^forces (\([0-9]*\)):$/\1/p' <<<"$plugins")
models=$(sed -n 's/^cloth models (\([0-9]*\)):$/\1/p' <<<"$plugins")
echo "check-package: telar-cli plugins lists ${scenes:-0} scenes, ${forces:-0} forces and" \
    "${models:-0} cloth models"
[ "${scenes:-0}" -eq 8 ] && [ "${forces:-0}" -eq 5 ] && [ "${models:-0}" -eq 1 ] ||
    fail "expected 14 plugins (8 scenes: the seed's 6, cantilever and drape; 5 forces; 1 cloth" \
        "model, the study's energies)"
! grep -q '^failures (' <<<"$plugins" || fail "a plugin failed to load"
grep -q "/usr/lib/telar/plugins/scenes/" <<<"$plugins" || fail "the plugins are not the installed ones"

cd /tmp
telar-cli run flag --duration 1 --json >/tmp/check-package-run.json
grep -q '"healthy": *true' /tmp/check-package-run.json || fail "telar-cli run flag: $(cat /tmp/check-package-run.json)"
rm -f /tmp/check-package-flag.png
xvfb-run -a -s "-screen 0 1280x800x24" telar --scene flag --grab /tmp/check-package-flag.png \
    --after 1
head -c 8 /tmp/check-package-flag.png | grep -q PNG || fail "the capture is not a PNG"
# The PNG's IHDR: width and height, big-endian, at bytes 16..23 (the default 960x600).
dims=$(od -An -tu1 -j16 -N8 /tmp/check-package-flag.png | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}')
[ "$dims" = 960x600 ] || fail "the capture is $dims, not 960x600"
size=$(stat -c %s /tmp/check-package-flag.png)
[ "$size" -gt 8000 ] || fail "the capture is only $size bytes (a blank picture?)"
# The cloth was drawn: the same capture without the cloths is a different picture.
xvfb-run -a -s "-screen 0 1280x800x24" telar --scene flag --grab /tmp/check-package-bare.png \
    --after 1 --hide-cloths
! cmp -s /tmp/check-package-flag.png /tmp/check-package-bare.png ||
    fail "the capture with the flag equals the one without it: the cloth was not drawn"
echo "check-package: capture of the installed app: $dims, $size bytes, the flag drawn"

# The SDK: what a plugin's build needs (the package only suggests it), then both examples
# built against the installed package and run through TELAR_PLUGIN_PATH.
t=$SECONDS
apt-get install -y -q --no-install-recommends cmake g++ make qt6-base-dev libeigen3-dev \
    >/tmp/check-package-sdk-apt.log 2>&1 ||
    { tail -20 /tmp/check-package-sdk-apt.log >&2; fail "apt-get install of the build tools failed"; }
echo "check-package: build tools for the SDK installed in $((SECONDS - t)) s"
bash "$check_sdk" /usr /usr/share/doc/telar/examples /tmp/check-sdk || fail "the plugin SDK check failed"
echo "check-package: the plugin SDK checked in $((SECONDS - t)) s"

apt-get remove -y -q telar >/dev/null
for f in /usr/bin/telar /usr/bin/telar-cli /usr/lib/telar /usr/include/telar /usr/lib/cmake/Telar \
    /usr/share/doc/telar/examples; do
    [ ! -e "$f" ] || fail "$f is still there after apt-get remove"
done
echo "check-package: installed, ran and removed cleanly"
