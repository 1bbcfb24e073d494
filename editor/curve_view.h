#pragma once
// The curve view: a plain QWidget (QPainter, so it runs offscreen) that turns mouse and
// key events into the editor's edits (curve_edits.h) and pushes them to the document it is
// given (editor/document_model.h), whose current clip and time it shows. Drawing is curve_painter.h, hit-testing curve_geometry.h; this class only keeps
// the gesture in progress. A drag pushes start document + total offset on every move
// with one merge key and commits on release: one undo step per drag.
#include <QWidget>

#include <optional>
#include <vector>

#include "editor/channels.h"
#include "editor/curve_edits.h"
#include "editor/curve_forms.h"
#include "editor/graph_output_preview.h"
#include "editor/selection.h"
#include "editor/view_actions.h"
#include "editor/view_transform.h"

class QAction;
class QMenu;

namespace kinema::editor {

class DocumentModel;

// Mouse navigation, as in the tool the user knows (Settings). Both: wheel zooms about the
// cursor, middle drag pans. Blender adds Ctrl+middle drag to zoom and Alt+left drag to pan
// (its emulated three-button mouse); Maya adds Alt+middle drag to pan and Alt+right drag to
// zoom. A zoom drag scales time by 1.01 per pixel to the right and values by 1.01 per pixel up.
enum class Navigation : unsigned char { Blender, Maya };

class CurveView : public QWidget {
    Q_OBJECT
public:
    explicit CurveView(DocumentModel& model, QWidget* parent = nullptr);

    // The clip shown: the document's current clip (0: none).
    ClipId clip() const { return clip_; }
    // While a graph is current (and no weight curve is open) the view shows its output,
    // read only (editor/graph_output_preview.h).
    bool showsGraphOutput() const;
    const GraphOutputPreview& graphOutput() const { return graphOutput_; }

    // Call after the channel toggles (visible, locked, solo, filtered) changed.
    void channelsChanged();

    std::vector<Channel>& channels() { return channels_; }
    const std::vector<Channel>& channels() const { return channels_; }
    const Selection& selection() const { return selection_; }
    void setSelection(Selection selection);
    const ViewTransform& viewTransform() const { return view_; }
    // Sets the view; a later resize no longer re-frames.
    void setViewTransform(const ViewTransform& view);

    double playhead() const { return playhead_; }
    // Sets the document's current time, which every view shows.
    void setPlayhead(double t);
    SnapOptions& snap() { return snap_; }
    bool normalised() const { return normalised_; }
    void setNormalised(bool on);
    Navigation navigation() const { return navigation_; }
    void setNavigation(Navigation navigation) { navigation_ = navigation; }
    // Euler rotations in degrees (the default) or in radians, their stored unit.
    bool eulerInDegrees() const { return degrees_; }
    void setEulerInDegrees(bool on);

    // Where Home and F put the framed keys: the view inside the rulers, less a margin.
    QRectF plotArea() const;
    void frameAll();
    void frameSelection();
    void selectAll();
    void selectNone();
    void deleteSelection();
    void copySelection();
    void paste();
    void setInterpolation(Interpolation interpolation);
    void setTangentMode(TangentMode mode);
    // Numeric entry: applies the given fields (display units) to the selected keys.
    void setFields(const KeyFields& fields, const QString& label);

signals:
    // A change was pushed to the history (also every step of a drag).
    void edited();
    void selectionChanged();
    void playheadChanged(double t);
    // channels() was built afresh (another clip, or the document changed outside a drag).
    void channelsRebuilt();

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
    enum class Gesture { None, Pan, Zoom, Scrub, Box, Keys, Handle };
    // The view's actions, each declared once with its shortcut; the context menu and the
    // key handling both use them.
    struct Actions {
        explicit Actions(QWidget* owner) : keys(owner) {}
        ViewActions keys;
        std::vector<QAction*> interpolation, tangents;
        QAction *copy = nullptr, *paste = nullptr, *remove = nullptr, *selectAll = nullptr, *selectNone = nullptr,
                *frameAll = nullptr, *frameSelection = nullptr;
    };
    void buildActions();
    const Document& doc() const;
    const Clip* currentClip() const;
    // The document's current clip became `clip`: shows it and frames all its keys.
    void showClip(ClipId clip);
    void documentChanged();
    void showTime(double t);
    void rebuildChannels();
    void dropStaleSelection();
    void push(Document doc, const QString& label, const char* mergeKey = nullptr);
    void scrubTo(double x);

    DocumentModel& model_;
    Actions actions_{this};
    ClipId clip_ = 0;
    int clipIndex_ = -1;  // clip_'s index in the current document value
    std::vector<Channel> channels_;
    std::vector<char> shown_;
    Selection selection_;
    ViewTransform view_;
    double playhead_ = 0;
    SnapOptions snap_;
    bool normalised_ = false;
    bool degrees_ = true;
    Navigation navigation_ = Navigation::Blender;
    ViewTransform zoomStart_;
    bool autoFrame_ = false;  // framed by setClip and not navigated since: a resize frames again
    CopiedKeys clipboard_;
    GraphOutputPreview graphOutput_;
    CurveForms forms_;  // the drawn curves' runtime forms, kept between paints

    Gesture gesture_ = Gesture::None;
    QPointF pressPos_, lastPos_;
    Qt::KeyboardModifiers pressModifiers_;
    bool dragStarted_ = false;
    std::optional<KeyDrag> keyDrag_;
    Document handleStart_;
    KeyId grabbed_;
    double grabTime_ = 0, grabValue_ = 0;
    std::optional<QRectF> box_;
};

}  // namespace kinema::editor
