#pragma once
// Animation > Reduce Keys…: keyframe reduction (model/reduce.h) on the current clip, for
// the tracks of the selected nodes, or for every track when no node is selected. The
// dialog takes the mode and the tolerances (docs/REDUCE.md); the reduction runs off the
// GUI thread and is one undo step "Reduce keys".
#include <QDialog>

#include <optional>
#include <vector>

#include "model/reduce.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace kinema::editor {

class DocumentModel;

// The tracks Reduce Keys works on: those of the current clip on the selected nodes
// (all of the clip's when none is selected).
std::vector<TrackId> reduceTargets(const DocumentModel& model);

// Reduces `tracks` of the current clip and pushes the result as one step; nullopt when
// there is no clip, nothing changed, or the user cancelled. The report says per track
// what happened.
std::optional<ReduceReport> reduceKeys(DocumentModel& model, const ReduceOptions& options,
                                       const std::vector<TrackId>& tracks, QWidget* parent);

class ReduceDialog : public QDialog {
    Q_OBJECT
public:
    explicit ReduceDialog(const DocumentModel& model, QWidget* parent = nullptr);
    ReduceOptions options() const;

private:
    QComboBox* mode_ = nullptr;
    QDoubleSpinBox *position_ = nullptr, *rotation_ = nullptr, *scale_ = nullptr, *weight_ = nullptr;
};

// A few lines for the user: keys before and after, the largest errors.
QString reduceSummary(const ReduceReport& report);

}  // namespace kinema::editor
