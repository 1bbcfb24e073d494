#pragma once
// The Properties panel's Subdivision section for the active node's mesh (docs/VIEWPORT.md,
// "Subdivision"): the viewport's preview level (Off, 1, 2, 3) and the scheme (Loop for a
// triangle mesh, Catmull-Clark for a quad cage exported as triangle pairs). A change sets
// or removes the mesh's extras.kinema.subdivision mark in the document's kept glTF JSON
// (io/subdivision_mark.h): one undo step, saved with the document, written by export.
#include <QGroupBox>

#include <vector>

#include "io/subdivision_mark.h"
#include "model/asset.h"
#include "model/cow.h"

class QComboBox;

namespace kinema::editor {

class DocumentModel;

class SubdivisionProperties : public QGroupBox {
    Q_OBJECT
public:
    explicit SubdivisionProperties(DocumentModel& model, QWidget* parent = nullptr);

    QComboBox* levelBox() const { return level_; }    // 0: off (not a cage), 1..3
    QComboBox* schemeBox() const { return scheme_; }  // 0: Loop, 1: Catmull-Clark

signals:
    void edited(const QString& label);

private:
    void refresh();
    void edit();

    DocumentModel& model_;
    QComboBox* level_ = nullptr;
    QComboBox* scheme_ = nullptr;
    int mesh_ = -1;  // the active node's mesh, -1 for none
    // Read from the kept JSON once per source value, not per document change.
    Cow<SourceAsset> seen_;
    std::vector<int> nodeMeshes_;
    SubdivisionMarks marks_;
};

}  // namespace kinema::editor
