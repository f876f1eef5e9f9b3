#!/usr/bin/env bash
# Packaging check: builds the release .deb with CPack, installs it with apt,
# validates the desktop entry and the AppStream metainfo, and starts both
# programs from their installed places (the GUI through its menu entry's Exec).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/package
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRASHSPEED_BUILD_TESTS=OFF >/dev/null
cmake --build "$build"
(cd "$build" && cpack -G DEB)
deb=$(ls "$build"/crashspeed_*.deb | head -n 1)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Depends
DEBIAN_FRONTEND=noninteractive apt-get install -y --reinstall "./$deb" >/dev/null

desktop=/usr/share/applications/org.crashspeed.CrashSpeed.desktop
desktop-file-validate "$desktop"
appstreamcli validate --no-net /usr/share/metainfo/org.crashspeed.CrashSpeed.metainfo.xml
test -f /usr/share/icons/hicolor/scalable/apps/crashspeed.svg
test -f /usr/share/icons/hicolor/48x48/apps/crashspeed.png
test -f /usr/share/man/man1/crashspeed.1 && test -f /usr/share/man/man1/crashspeed-cli.1

/usr/bin/crashspeed-cli --version
/usr/bin/crashspeed-cli eval throw-searle >/dev/null
exec_line=$(sed -n 's/^Exec=//p' "$desktop" | head -n 1)
runtime=$(mktemp -d)
chmod 700 "$runtime"
XDG_RUNTIME_DIR="$runtime" QT_QPA_PLATFORM=offscreen timeout 60 $exec_line --quit-when-shown
echo "installed package starts from its menu entry and from the command line"
