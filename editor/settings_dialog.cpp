#include "editor/settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QVBoxLayout>

namespace kinema::editor {

SettingsDialog::SettingsDialog(const EditorSettings& s, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Settings"));
    setObjectName(QStringLiteral("settingsDialog"));
    autosave_ = new QDoubleSpinBox(this);
    autosave_->setRange(0, 3600);
    autosave_->setDecimals(0);
    autosave_->setSuffix(tr(" s"));
    autosave_->setSpecialValueText(tr("off"));
    autosave_->setValue(s.autosaveSeconds);
    units_ = new QComboBox(this);
    units_->addItems({tr("Degrees"), tr("Radians")});
    units_->setCurrentIndex(s.eulerInDegrees ? 0 : 1);
    navigation_ = new QComboBox(this);
    navigation_->addItems({tr("Blender-like (middle drag pans, Ctrl+middle drag zooms)"), tr("Maya-like (Alt+middle drag pans, Alt+right drag zooms)")});
    navigation_->setCurrentIndex(s.mayaNavigation ? 1 : 0);
    format_ = new QComboBox(this);
    format_->addItems({tr("glTF binary (.glb)"), tr("glTF (.gltf + .bin)"), tr("three.js clip JSON"), tr("three.js mixer recipe")});
    format_->setCurrentIndex(s.exportFormat);
    mode_ = new QComboBox(this);
    mode_->addItems({tr("Cubic (exact)"), tr("Linear at the frame rate"), tr("Step")});
    mode_->setCurrentIndex(s.exportMode);
    fps_ = new QDoubleSpinBox(this);
    fps_->setRange(1, 1000);
    fps_->setValue(s.exportFps);
    tolerance_ = new QDoubleSpinBox(this);
    tolerance_->setRange(1e-6, 10);
    tolerance_->setDecimals(6);
    tolerance_->setSuffix(QStringLiteral(" °"));
    tolerance_->setValue(s.exportToleranceDegrees);

    auto* editing = new QGroupBox(tr("Editing"), this);
    auto* e = new QFormLayout(editing);
    e->addRow(tr("Autosave every"), autosave_);
    e->addRow(tr("Euler rotations in"), units_);
    e->addRow(tr("Curve editor navigation"), navigation_);
    auto* exporting = new QGroupBox(tr("Export defaults"), this);
    auto* x = new QFormLayout(exporting);
    x->addRow(tr("Format"), format_);
    x->addRow(tr("Keys"), mode_);
    x->addRow(tr("Frame rate"), fps_);
    x->addRow(tr("Euler fit tolerance"), tolerance_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(editing);
    layout->addWidget(exporting);
    layout->addWidget(buttons);
}

EditorSettings SettingsDialog::settings() const
{
    EditorSettings s;
    s.autosaveSeconds = autosave_->value();
    s.eulerInDegrees = units_->currentIndex() == 0;
    s.mayaNavigation = navigation_->currentIndex() == 1;
    s.exportFormat = format_->currentIndex();
    s.exportMode = mode_->currentIndex();
    s.exportFps = fps_->value();
    s.exportToleranceDegrees = tolerance_->value();
    return s;
}

}  // namespace kinema::editor
