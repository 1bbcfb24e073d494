#pragma once
// The editor's settings, kept in QSettings: what each key means and its default, in one
// place for the Settings dialog and the panels that read them.
#include <QString>

namespace kinema::editor {

struct EditorSettings {
    double autosaveSeconds = 60;  // 0: off
    bool eulerInDegrees = true;   // the curve editor shows Euler rotations in degrees
    bool mayaNavigation = false;  // curve editor navigation: Blender-like (false) or Maya-like
    // The export dialog's defaults (it also remembers the last choices here).
    int exportFormat = 0;  // glb, gltf, three.js JSON, three.js recipe
    int exportMode = 0;    // cubic, linear, step
    double exportFps = 30;
    double exportToleranceDegrees = 0.01;

    static EditorSettings load();
    void save() const;
};

}  // namespace kinema::editor
