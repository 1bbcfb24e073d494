#pragma once
// The timeline's scrub bar: a plain QWidget (QPainter, so it runs offscreen) showing the
// span of what the views show, [0, duration], with frame ticks, the play range, the key
// times of the selected nodes (of the whole clip when none is selected) and the playhead.
// A click or drag sets the document's current time, snapped to frames. The span, play
// range and frame rate are the Timeline's (setView); time, clip and selection come from the
// document model it follows.
#include <QWidget>

#include <vector>

#include "editor/transport.h"

namespace kinema::editor {

class DocumentModel;

class TimelineBar : public QWidget {
    Q_OBJECT
public:
    explicit TimelineBar(DocumentModel& model, QWidget* parent = nullptr);

    void setView(PlayRange shown, PlayRange play, double fps);
    PlayRange shown() const { return shown_; }
    PlayRange play() const { return play_; }
    double fps() const { return fps_; }

    // The key times drawn as ticks (editor/timeline_content.h keyTimes).
    const std::vector<double>& keyTicks() const { return keyTicks_; }

    // Pixel column of time t, and the time at column x (unsnapped, unclamped).
    double xOf(double t) const;
    double timeAt(double x) const;

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void updateTicks();
    void scrubTo(double x);

    DocumentModel& model_;
    PlayRange shown_, play_;
    double fps_ = 30;
    std::vector<double> keyTicks_;
};

}  // namespace kinema::editor
