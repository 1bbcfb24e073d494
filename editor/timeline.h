#pragma once
// The timeline and transport panel: play/pause, loop, go to start/end, step one frame, the
// frame rate, the current time and frame, the play range, and the scrub bar
// (editor/timeline_bar.h). It plays what the views show, the current graph when there is
// one, else the current clip (editor/timeline_content.h shownRange), by setting the
// document model's time, so every view's playhead follows.
//
// Playback follows real time: the time is where play began plus the elapsed time of a
// QElapsedTimer (editor/transport.h playPosition); the ~60 Hz QTimer only asks for the next
// position. The frame rate (default: the current clip's fps) sets snapping and stepping
// only; it is a view setting, never written to the clip.
//
// The actions have Qt::WidgetWithChildrenShortcut context on this panel: a window that
// adds them to a menu decides their context there.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "editor/transport.h"

class QAction;
class QLineEdit;

namespace kinema::editor {

class DocumentModel;
class TimelineBar;

class Timeline : public QWidget {
    Q_OBJECT
public:
    explicit Timeline(DocumentModel& model, QWidget* parent = nullptr);

    // Space; checkable, checked while playing.
    QAction* playAction() const { return play_; }
    // Checkable; on by default.
    QAction* loopAction() const { return loop_; }
    // Shift+Left or Ctrl+Home; Shift+Right or Ctrl+End (Home and End frame the curve view).
    QAction* goToStartAction() const { return start_; }
    QAction* goToEndAction() const { return end_; }
    // Left, Right.
    QAction* stepBackAction() const { return back_; }
    QAction* stepForwardAction() const { return forward_; }
    TimelineBar* bar() const { return bar_; }

    bool isPlaying() const { return timer_.isActive(); }
    void setPlaying(bool on);
    bool isLooping() const;
    void setLooping(bool on);
    double fps() const { return fps_; }
    void setFps(double fps);
    // The span of what is shown, [0, duration], and the part of it that plays.
    PlayRange shownRange() const { return shown_; }
    PlayRange playRange() const { return range_; }
    // Clamped into the shown range; an end before the start becomes the start.
    void setPlayRange(PlayRange range);

    // Transport, within the play range.
    void stepFrames(long frames);
    void goToStart();
    void goToEnd();

signals:
    void playingChanged(bool playing);

private:
    // The current clip or graph changed: its span, the whole of it as play range, its fps.
    void showContent();
    void documentChanged();
    void showTime(double t);
    void tick();
    void updateFields();
    void updateBar();
    QLineEdit* addField(const QString& name, void (Timeline::*apply)(double));
    void typedTime(double t);
    void typedFrame(double frame);
    void typedStart(double t);
    void typedEnd(double t);

    DocumentModel& model_;
    TimelineBar* bar_ = nullptr;
    QAction* play_ = nullptr;
    QAction* loop_ = nullptr;
    QAction* start_ = nullptr;
    QAction* end_ = nullptr;
    QAction* back_ = nullptr;
    QAction* forward_ = nullptr;
    QLineEdit* fpsField_ = nullptr;
    QLineEdit* timeField_ = nullptr;
    QLineEdit* frameField_ = nullptr;
    QLineEdit* startField_ = nullptr;
    QLineEdit* endField_ = nullptr;

    PlayRange shown_, range_;
    double fps_ = 30;
    QTimer timer_;
    QElapsedTimer clock_;
    double playFrom_ = 0;    // the time at which clock_ started
    double lastPlayed_ = 0;  // the time the last tick set: any other time is a seek
};

}  // namespace kinema::editor
