#pragma once
// The Problems panel: diagnose()'s findings for the open document (model/diagnose.h), one
// row each, with Fix (the finding's repair, on its track only) and Fix all (what
// `kinema-cli fix` does). Each fix is one undo entry pushed to the document it is given,
// which it follows; it diagnoses again only when the document value changed.
#include <QWidget>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "graph/validate_graph.h"
#include "model/diagnose.h"
#include "model/repair_plan.h"

class QLabel;
class QMenu;
class QPushButton;
class QTreeWidget;

namespace kinema::editor {

class DocumentModel;

class ProblemsPanel : public QWidget {
    Q_OBJECT
public:
    enum Column { kSeverity, kClip, kNode, kTrack, kKind, kTimes, kMessage, kFix, kColumns };

    explicit ProblemsPanel(DocumentModel& model, QWidget* parent = nullptr);

    const std::vector<Finding>& findings() const { return findings_; }
    // graph/'s validation problems of every graph, listed after the findings; choosing one
    // makes its graph and node current (the Graph Editor shows them).
    struct GraphRow {
        GraphId graph = 0;
        GraphProblem problem;
    };
    const std::vector<GraphRow>& graphProblems() const { return graphProblems_; }
    std::size_t diagnoseRuns() const { return diagnoseRuns_; }
    QTreeWidget* list() const { return list_; }
    QPushButton* fixButton() const { return fix_; }
    QPushButton* fixAllButton() const { return fixAll_; }
    // Shown as a submenu of a finding's context menu (the main window's Rotation menu,
    // which acts on the selected finding's track); not owned.
    void setTrackMenu(QMenu* menu) { trackMenu_ = menu; }

    // The finding of the list's current row, if any.
    std::optional<std::size_t> currentFinding() const;
    void selectFinding(std::size_t index);
    // Applies finding `index`'s repair to its track; false when it has none or nothing changed.
    bool fix(std::size_t index);
    bool fixAll();

signals:
    // The user chose a finding: show its clip, track and keys.
    void findingSelected(const kinema::Finding& finding);
    // A fix was pushed to the history; `report` says what it changed.
    void edited(const QString& report);
    // A fix ran and changed nothing, or failed.
    void reported(const QString& report);

private:
    // After every change of the document value; cheap when the value is the same.
    void documentChanged();
    void rebuild();
    void currentChanged();
    void contextMenu(const QPoint& pos);
    void showReport(const QString& report);
    // Applies a plan as one undo entry labelled `label` and reports it.
    bool run(const RepairPlanOptions& options, const std::string& label);

    DocumentModel& model_;
    std::optional<Document> diagnosed_;  // the value findings_ belong to
    std::vector<Finding> findings_;
    std::vector<GraphRow> graphProblems_;
    std::size_t diagnoseRuns_ = 0;
    QTreeWidget* list_ = nullptr;
    QPushButton* fix_ = nullptr;
    QPushButton* fixAll_ = nullptr;
    QLabel* report_ = nullptr;
    QMenu* trackMenu_ = nullptr;
};

}  // namespace kinema::editor
