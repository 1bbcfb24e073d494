#pragma once
// The Properties panel's graph-node group: a node of the current graph (the document's
// current graph node, chosen here or, later, in the graph editor) and its parameters by
// kind: a clip node's clip, start, speed and loop; a crossfade's mode, weight, start,
// duration and warp; an additive layer's weight and reference time; a time scale's factor;
// a mask's scene nodes (editor/mask_editor.h).
// Each committed change is one undo step (model/blend_graph_edits.h setGraphNodeParams);
// a value graph/ would refuse is shown with its reason and the field shows the document.
#include <QGroupBox>

#include "model/blend_graph.h"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace kinema::editor {

class DocumentModel;
class MaskEditor;
class NumberField;

class GraphNodeProperties : public QGroupBox {
    Q_OBJECT
public:
    explicit GraphNodeProperties(DocumentModel& model, QWidget* parent = nullptr);

    QComboBox* nodeBox() const { return node_; }
    QLineEdit* nameField() const { return name_; }
    QComboBox* clipBox() const { return clip_; }
    NumberField* startField() const { return start_; }
    NumberField* speedField() const { return speed_; }
    QComboBox* loopBox() const { return loop_; }
    QComboBox* modeBox() const { return mode_; }
    NumberField* weightField() const { return weight_; }
    NumberField* durationField() const { return duration_; }
    QCheckBox* warpBox() const { return warp_; }
    NumberField* referenceTimeField() const { return reference_; }
    NumberField* scaleField() const { return scale_; }
    QLabel* status() const { return status_; }
    MaskEditor* maskEditor() const { return mask_; }

signals:
    void edited(const QString& label);

private:
    void refresh();
    const GraphNode* node() const;
    // Applies `change` to a copy of the current node's parameters and pushes it.
    template <class Params, class Change>
    void editParams(const QString& label, Change change);
    void show(QWidget* field, bool on);

    DocumentModel& model_;
    QFormLayout* form_ = nullptr;
    QComboBox* node_ = nullptr;
    QLineEdit* name_ = nullptr;
    QComboBox* clip_ = nullptr;
    NumberField* start_ = nullptr;
    NumberField* speed_ = nullptr;
    QComboBox* loop_ = nullptr;
    QComboBox* mode_ = nullptr;
    NumberField* weight_ = nullptr;
    NumberField* duration_ = nullptr;
    QCheckBox* warp_ = nullptr;
    NumberField* reference_ = nullptr;
    NumberField* scale_ = nullptr;
    MaskEditor* mask_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace kinema::editor
