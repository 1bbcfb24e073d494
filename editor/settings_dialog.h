#pragma once
// Edit > Settings…: autosave interval, degrees or radians for Euler rotations, curve-editor
// navigation, and the export dialog's defaults.
#include <QDialog>

#include "editor/settings.h"

class QComboBox;
class QDoubleSpinBox;

namespace kinema::editor {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SettingsDialog(const EditorSettings& settings, QWidget* parent = nullptr);
    EditorSettings settings() const;

    QDoubleSpinBox* autosaveBox() const { return autosave_; }
    QComboBox* rotationUnitBox() const { return units_; }
    QComboBox* navigationBox() const { return navigation_; }

private:
    QDoubleSpinBox* autosave_ = nullptr;
    QComboBox* units_ = nullptr;
    QComboBox* navigation_ = nullptr;
    QComboBox* format_ = nullptr;
    QComboBox* mode_ = nullptr;
    QDoubleSpinBox* fps_ = nullptr;
    QDoubleSpinBox* tolerance_ = nullptr;
};

}  // namespace kinema::editor
