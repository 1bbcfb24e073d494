#pragma once
// The dope sheet: a plain QWidget (QPainter, so it runs offscreen) showing the current
// clip's keys as marks on rows (dope_rows.h) and turning mouse and key gestures into the
// edits of dope_edits.h, pushed to the document it is given (editor/document_model.h). It
// follows the model's clip, document and time; the selection is by (track id, key time),
// so it survives re-sorting, undo and edits made elsewhere.
//
// Gestures: click a mark to select it (shift adds, ctrl toggles), drag in empty space to
// box-select, drag selected marks to retime them (snapped to the clip's frames unless Alt
// is held or snapping is off; one undo step per drag), click a node row's triangle to
// collapse it, click or drag in the ruler to set the time, wheel to zoom time (over the
// labels: scroll the rows), middle-drag to pan. Keys: Delete, Ctrl+C, Ctrl+V (at the playhead), Ctrl+D, S (scale about the
// playhead), A / Alt+A (select all / none), Home (frame the clip). The same commands are on
// the context menu and public, for the main window's menus.
#include <QWidget>

#include <optional>
#include <set>
#include <vector>

#include "editor/dope_edits.h"
#include "editor/dope_rows.h"
#include "editor/view_actions.h"
#include "editor/view_transform.h"

namespace kinema::editor {

class DocumentModel;

class DopeSheet : public QWidget {
    Q_OBJECT
public:
    explicit DopeSheet(DocumentModel& model, QWidget* parent = nullptr);

    // The clip shown: the document's current clip (0: none).
    ClipId clip() const { return clip_; }
    const std::vector<DopeRow>& rows() const { return rows_; }
    // The row of a node's summary / of a track; -1 when not shown.
    int rowOfNode(NodeId node) const;
    int rowOfTrack(TrackId track) const;

    // Layout, so tests can aim real mouse events: the pixel x of a time, the pixel y of a
    // row's centre, and the inverse for x.
    double xOfTime(double t) const { return view_.x(t); }
    double timeAtX(double x) const { return view_.timeAt(x); }
    double yOfRow(std::size_t row) const;

    const MarkSet& selection() const { return selection_; }
    void setSelection(MarkSet selection);
    void selectAll();
    void selectNone();

    bool isCollapsed(NodeId node) const { return collapsed_.count(node) > 0; }
    void setCollapsed(NodeId node, bool collapsed);

    // Retimes snap the grabbed mark to a frame of the clip (on by default).
    bool snap() const { return snap_; }
    void setSnap(bool on) { snap_ = on; }

    const ViewTransform& viewTransform() const { return view_; }
    // Sets the view (x only is used); a later resize no longer re-frames.
    void setViewTransform(const ViewTransform& view);
    // Fits the clip's range [0, duration] (or its keys, if later) into the key area.
    void frameClip();

    // Commands on the selection, each one undo step ("Scale keys", "Delete keys",
    // "Paste keys", "Duplicate keys"); nothing selected (or copied) does nothing.
    void scaleSelection(double factor);  // about the playhead, model.time()
    void promptScale();                  // asks for the factor (QInputDialog), then scales
    void deleteSelection();
    void copySelection();
    void paste();  // the earliest copied key at the playhead
    void duplicateSelection();  // see dope_edits.h duplicateMarks: one frame after the last selected key

signals:
    void selectionChanged();
    // A change was pushed to the history (also every step of a drag).
    void edited();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void buildActions();  // dope_sheet_commands.cpp
    enum class Gesture { None, Pan, Scrub, Box, Marks };
    struct Hit {
        int row = -1;
        std::optional<double> time;  // the mark's time, when the press is on one
    };
    const Document& doc() const;
    const Clip* currentClip() const;
    double fps() const;
    void showClip(ClipId clip);
    void documentChanged();
    void rebuildRows();
    // Scrolls the rows up by `pixels`, kept between the first row and the last.
    void scrollBy(double pixels);
    Hit hitTest(QPointF pos) const;
    void select(const std::vector<KeyMark>& marks, Qt::KeyboardModifiers modifiers);
    void scrubTo(double x);
    void push(Document doc, const QString& label, const char* mergeKey = nullptr);
    void applyEdit(MarkEdit edit, const QString& label);

    DocumentModel& model_;
    ClipId clip_ = 0;
    std::vector<DopeRow> rows_;
    std::set<NodeId> collapsed_;
    MarkSet selection_;
    ViewTransform view_;
    double scroll_ = 0;  // rows scrolled up by this many pixels
    bool snap_ = true;
    bool autoFrame_ = false;  // framed by showClip and not navigated since: a resize frames again
    CopiedMarks clipboard_;
    // Each command declared once with its shortcut: the context menu and the keys use these.
    ViewActions actions_{this};
    QAction *scale_ = nullptr, *copy_ = nullptr, *paste_ = nullptr, *duplicate_ = nullptr, *remove_ = nullptr,
            *selectAll_ = nullptr, *selectNone_ = nullptr, *frame_ = nullptr;

    // The gesture in progress.
    Gesture gesture_ = Gesture::None;
    QPointF pressPos_, lastPos_;
    Qt::KeyboardModifiers pressModifiers_;
    bool dragStarted_ = false;
    bool dragPushed_ = false;   // the retime has pushed an entry that release must commit
    std::vector<KeyMark> grabbed_;  // the marks under the press
    double grabTime_ = 0;
    Document dragStart_;
    MarkSet dragMarks_;
    std::optional<QRectF> box_;
};

}  // namespace kinema::editor
