#!/usr/bin/env bash
# Remakes the application screenshots of docs/APPLICATION.md and docs/USER-GUIDE.md from
# the build in build/ (or $KINEMA_BUILD), in a virtual display. Needs xvfb-run, import
# (imagemagick) and, for the export dialog and report, xdotool.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${KINEMA_BUILD:-build}/bin/kinema
shots=docs/screenshots
cube=../shared/assets/blender-io-roundtrip/03_animated_cube/03_animated_cube.gltf
out=$(mktemp -d)
export XDG_CONFIG_HOME=$out/config XDG_DATA_HOME=$out/data  # default layout and settings, no recovery files

shot() {  # shot NAME ARGS... : start the editor, wait, grab the screen
    local name=$1; shift
    xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "$bin --no-recovery $* & sleep 4; import -window root $shots/$name.png; kill \$!"
}

shot main-window resources/demo.kinema
shot guide-import "$cube" --raise problemsDock --select-finding 0
shot guide-fix "$cube" --raise problemsDock --select-finding 0 --fix-finding 0
shot guide-dope-sheet resources/demo.kinema --clip look_around --raise dopeSheetDock
# The viewport (docs/VIEWPORT.md): the dock cut out of the window.
shot viewport-demo resources/demo.kinema --clip nod --time 0.5 --select-node head
shot viewport-rig ../shared/assets/khronos-samples/rigged_figure.glb --time 0.6 --select-node arm_joint_R_1
for name in viewport-demo viewport-rig; do convert $shots/$name.png -crop 1500x330+0+35 +repage $shots/$name.png; done
# The dope sheet on a mocap-sized take (docs/DOPE-SHEET.md): bench/make_large_gltf.py's 21 MB
# file, 18,000 keys a curve, its dense rows drawn as bars. Loading it takes longer.
mkdir -p "$out/big"; python3 bench/make_large_gltf.py "$out/big/big.gltf" >/dev/null
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "$bin --no-recovery $out/big/big.gltf & sleep 14; import -window root $shots/dope-sheet-dense.png; kill \$!"
convert $shots/dope-sheet-dense.png -crop 1500x140+0+670 +repage $shots/dope-sheet-dense.png
# The curve editor's preview of lamp_performance's output, its crossfade "nod to look"
# watched, at 1.4 s (docs/CURVE-EDITOR.md, docs/BLEND-GRAPHS.md).
shot curve-editor-graph-output resources/demo.kinema --graph lamp_performance --watch-node 3 --time 1.4
convert $shots/curve-editor-graph-output.png -crop 1500x450+0+365 +repage $shots/curve-editor-graph-output.png
# graphshot NAME GRAPH TIME: the Graph Editor floated to 1500x520 over the window, framed
# (Home), with the playhead at TIME so the live weights show.
graphshot() {
    xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "
        $bin --no-recovery resources/demo.kinema --graph $2 --raise graphDock & sleep 4
        xdotool mousemove 900 940 click 1; sleep 0.3
        xdotool mousemove 343 867 click --repeat 3 --delay 60 1; xdotool type --delay 20 '$3'; xdotool key Return; sleep 0.3
        xdotool mousemove 60 674 click --repeat 2 --delay 80 1; sleep 1  # double-click the dock title: float it
        for w in \$(xdotool search --name '^Graph Editor\$'); do xdotool windowsize \$w 1500 520 windowmove \$w 40 60; done; sleep 1
        xdotool mousemove 700 520 click 1; xdotool key Home; sleep 0.5
        import -window root $shots/$1.png
        kill \$!"
}
if command -v xdotool >/dev/null; then
    # The user guide's shot: the demo's lamp_performance with node positions and two comment
    # frames (guide-graph.kinema; the demo itself has none), its crossfade "nod to look"
    # watched, at 1.4 s, the Graph Editor floated and framed.
    xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "
        $bin --no-recovery $shots/guide-graph.kinema --graph lamp_performance --raise graphDock --watch-node 3 --time 1.4 & sleep 4
        xdotool mousemove 900 940 click 1; sleep 0.3
        xdotool mousemove 60 674 click --repeat 2 --delay 80 1; sleep 1
        for w in \$(xdotool search --name '^Graph Editor\$'); do xdotool windowsize \$w 1500 560 windowmove \$w 40 60; done; sleep 1
        xdotool mousemove 1450 560 click 1; xdotool key Home; sleep 0.5
        import -window root $shots/guide-graph.png
        kill \$!"
    graphshot graph-editor-lamp lamp_performance 1.4
    graphshot graph-editor-recipe nod_look_recipe 1.4
    xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "
        $bin --no-recovery resources/demo.kinema & sleep 4
        xdotool mousemove 900 940 click 1; sleep 0.5  # no window manager: a click on the status bar activates the window
        xdotool key ctrl+e; sleep 1
        xdotool key ctrl+a; xdotool type --delay 5 '$out/lamp.glb'; sleep 0.5
        import -window root $shots/guide-export-dialog.png
        xdotool key Return; sleep 3
        import -window root $shots/guide-export.png
        kill \$!"
fi
rm -rf "$out"
