#include "editor/settings.h"

#include <QSettings>

namespace kinema::editor {

EditorSettings EditorSettings::load()
{
    const QSettings s;
    const EditorSettings d;
    EditorSettings e;
    e.autosaveSeconds = s.value(QStringLiteral("autosave/seconds"), d.autosaveSeconds).toDouble();
    e.eulerInDegrees = s.value(QStringLiteral("curves/eulerInDegrees"), d.eulerInDegrees).toBool();
    e.mayaNavigation = s.value(QStringLiteral("curves/mayaNavigation"), d.mayaNavigation).toBool();
    e.exportFormat = s.value(QStringLiteral("export/format"), d.exportFormat).toInt();
    e.exportMode = s.value(QStringLiteral("export/mode"), d.exportMode).toInt();
    e.exportFps = s.value(QStringLiteral("export/fps"), d.exportFps).toDouble();
    e.exportToleranceDegrees = s.value(QStringLiteral("export/toleranceDegrees"), d.exportToleranceDegrees).toDouble();
    return e;
}

void EditorSettings::save() const
{
    QSettings s;
    s.setValue(QStringLiteral("autosave/seconds"), autosaveSeconds);
    s.setValue(QStringLiteral("curves/eulerInDegrees"), eulerInDegrees);
    s.setValue(QStringLiteral("curves/mayaNavigation"), mayaNavigation);
    s.setValue(QStringLiteral("export/format"), exportFormat);
    s.setValue(QStringLiteral("export/mode"), exportMode);
    s.setValue(QStringLiteral("export/fps"), exportFps);
    s.setValue(QStringLiteral("export/toleranceDegrees"), exportToleranceDegrees);
}

}  // namespace kinema::editor
