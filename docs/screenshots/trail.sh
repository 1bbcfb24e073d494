#!/usr/bin/env bash
# Remakes docs/screenshots/viewport-trail.png (docs/VIEWPORT.md) from the build in build/
# (or $KINEMA_BUILD): BoxAnimated's rotation track, which turns 180 degrees about X, picked
# in the channel list, the view framed (Home) and zoomed on the trail. Needs xvfb-run,
# xdotool and import (imagemagick).
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${KINEMA_BUILD:-build}/bin/kinema
out=$(mktemp -d)
export XDG_CONFIG_HOME=$out/config XDG_DATA_HOME=$out/data
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "
    $bin --no-recovery ../shared/assets/khronos-samples/BoxAnimated.glb --time 0.5 --select-track 0 & sleep 5
    xdotool mousemove 200 250 click 1; sleep 0.3; xdotool key Home; sleep 0.5
    xdotool mousemove 750 165; for i in 1 2 3 4; do xdotool click 4; sleep 0.1; done; sleep 0.8
    import -window root $out/trail.png
    kill \$!"
convert $out/trail.png -crop 800x330+350+35 +repage docs/screenshots/viewport-trail.png
rm -rf "$out"
