#pragma once
// Export…: format (.glb, .gltf, three.js clip JSON, three.js recipe), mode (cubic, linear
// at an fps, step), the Euler fit tolerance, which clips or which graph to bake, and the
// file. The choices are remembered in QSettings ("export/..."), as the Settings' default
// export options. The dialog only asks; editor/export_job.h does the export. Before it
// does, the dialog lists what diagnose calls an error in the clips chosen (a CUBICSPLINE
// swing across a sign flip, a norm dip, NaN), each with the repair that fixes it: the
// export writes the motion as it plays, and the Rotation menu or the Problems panel repairs it.
#include <QDialog>
#include <QString>

#include <utility>
#include <vector>

#include "editor/export_job.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QRadioButton;

namespace kinema::editor {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    // `suggested`: the file offered.
    ExportDialog(const Document& doc, const QString& suggested, QWidget* parent = nullptr);

    ExportRequest request() const;

    // For tests and scripted use: the widgets by role.
    QComboBox* formatBox() const { return format_; }
    QComboBox* modeBox() const { return mode_; }
    QDoubleSpinBox* fpsBox() const { return fps_; }
    QDoubleSpinBox* toleranceBox() const { return tolerance_; }
    QListWidget* clipList() const { return clips_; }
    QRadioButton* bakeGraphButton() const { return bakeGraph_; }
    QComboBox* graphBox() const { return graph_; }
    QLineEdit* outputField() const { return output_; }
    QComboBox* subdivideBox() const { return subdivide_; }  // 0: no; 1..3: cages at level; 4..6: every mesh at level - 3
    QLabel* findingsLabel() const { return findings_; }

    void accept() override;

private:
    void formatChanged();
    void refresh();
    void browse();

    QComboBox* format_ = nullptr;
    QComboBox* mode_ = nullptr;
    QDoubleSpinBox* fps_ = nullptr;
    QDoubleSpinBox* tolerance_ = nullptr;
    QRadioButton* exportClips_ = nullptr;
    QRadioButton* bakeGraph_ = nullptr;
    QListWidget* clips_ = nullptr;
    QComboBox* graph_ = nullptr;
    QComboBox* subdivide_ = nullptr;
    QLineEdit* output_ = nullptr;
    QLabel* why_ = nullptr;
    QLabel* findings_ = nullptr;
    std::vector<std::pair<QString, QString>> findingLines_;  // clip name, warning (io/export_findings.h)
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace kinema::editor
