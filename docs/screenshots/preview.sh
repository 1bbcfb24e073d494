#!/usr/bin/env bash
# Remakes the screenshots of docs/PREVIEW.md from the build in build/ (or $KINEMA_BUILD):
# the preview page in Debian's chromium (tests/conformance/preview_screenshot.mjs) and the
# editor's View > Preview in three.js in a virtual display (xvfb-run, xdotool, import).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${KINEMA_BUILD:-build}
shots=docs/screenshots
out=$(mktemp -d)
export XDG_CONFIG_HOME=$out/config XDG_DATA_HOME=$out/data  # default layout and settings, no recovery files
node tests/conformance/preview_screenshot.mjs --cli "$build/bin/kinema-cli" \
  --file ../shared/assets/khronos-samples/rigged_figure.glb --out $shots/preview-rig.png --time 0.8
# An xdg-open that opens nothing: the shot is of the editor, whose status bar shows the address.
mkdir -p $out/bin && printf '#!/bin/sh\nexit 0\n' > $out/bin/xdg-open && chmod +x $out/bin/xdg-open
PATH=$out/bin:$PATH xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "
    $build/bin/kinema --no-recovery resources/demo.kinema --graph nod_look_recipe & sleep 4
    xdotool mousemove 900 940 click 1; sleep 0.5  # no window manager: a click activates the window
    xdotool key alt+v; sleep 0.7
    import -window root $out/menu.png
    xdotool key t; sleep 2
    import -window root $out/status.png
    kill \$!"
convert $out/menu.png -crop 700x420+0+0 +repage $shots/preview-editor-menu.png
convert $out/status.png -crop 700x32+0+922 +repage $shots/preview-editor-status.png
rm -rf "$out"
