#pragma once
// The curve view: a plain QWidget (QPainter, so it runs offscreen) that turns mouse and
// key events into the editor's edits (curve_edits.h) and pushes them to the History it is
// given. Drawing is curve_painter.h, hit-testing curve_geometry.h; this class only keeps
// the gesture in progress. A drag pushes start document + total offset on every move
// with one merge key and commits on release: one undo step per drag.
#include <QWidget>

#include <optional>
#include <vector>

#include "editor/channels.h"
#include "editor/curve_edits.h"
#include "editor/selection.h"
#include "editor/view_transform.h"
#include "model/history.h"

class QMenu;

namespace kinema::editor {

class CurveView : public QWidget {
    Q_OBJECT
public:
    explicit CurveView(History& history, QWidget* parent = nullptr);

    // Shows clip `clip` of the current document (-1: none) and frames all its keys.
    void setClip(int clip);
    int clip() const { return clip_; }

    // Call after the document changed outside the view (undo, redo, another panel).
    void documentChanged();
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
    void setPlayhead(double t);
    SnapOptions& snap() { return snap_; }
    bool normalised() const { return normalised_; }
    void setNormalised(bool on);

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
    enum class Gesture { None, Pan, Scrub, Box, Keys, Handle };
    const Document& doc() const { return history_.current(); }
    const Clip* currentClip() const;
    void rebuildChannels();
    void dropStaleSelection();
    void push(Document doc, const QString& label, const char* mergeKey = nullptr);
    void scrubTo(double x);

    History& history_;
    int clip_ = -1;
    std::vector<Channel> channels_;
    std::vector<char> shown_;
    Selection selection_;
    ViewTransform view_;
    double playhead_ = 0;
    SnapOptions snap_;
    bool normalised_ = false;
    bool autoFrame_ = false;  // framed by setClip and not navigated since: a resize frames again
    CopiedKeys clipboard_;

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
