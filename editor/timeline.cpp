#include "editor/timeline.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

#include "editor/document_model.h"
#include "editor/timeline_bar.h"
#include "editor/timeline_content.h"

namespace kinema::editor {

namespace {
constexpr int kTickMs = 16;  // only asks for a redraw; the time comes from the clock
constexpr double kDefaultFps = 30;

double parseNumber(const QString& text, bool* ok)
{
    const double v = text.trimmed().toDouble(ok);
    return *ok ? v : QLocale().toDouble(text.trimmed(), ok);
}
}  // namespace

Timeline::Timeline(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    setFocusPolicy(Qt::ClickFocus);  // a click on the panel puts its shortcuts in reach
    auto action = [this](QStyle::StandardPixmap icon, const QString& text, QList<QKeySequence> keys) {
        auto* a = new QAction(style()->standardIcon(icon), text, this);
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
        return a;
    };
    start_ = action(QStyle::SP_MediaSkipBackward, tr("Go to start"),
                    {QKeySequence(Qt::SHIFT | Qt::Key_Left), QKeySequence(Qt::CTRL | Qt::Key_Home)});
    back_ = action(QStyle::SP_MediaSeekBackward, tr("Step back one frame"), {QKeySequence(Qt::Key_Left)});
    play_ = action(QStyle::SP_MediaPlay, tr("Play"), {QKeySequence(Qt::Key_Space)});
    play_->setCheckable(true);
    forward_ = action(QStyle::SP_MediaSeekForward, tr("Step forward one frame"), {QKeySequence(Qt::Key_Right)});
    end_ = action(QStyle::SP_MediaSkipForward, tr("Go to end"),
                  {QKeySequence(Qt::SHIFT | Qt::Key_Right), QKeySequence(Qt::CTRL | Qt::Key_End)});
    loop_ = action(QStyle::SP_BrowserReload, tr("Loop"), {});
    loop_->setCheckable(true);
    loop_->setChecked(true);

    auto* row = new QHBoxLayout;
    for (QAction* a : {start_, back_, play_, forward_, end_, loop_}) {
        auto* button = new QToolButton(this);
        button->setDefaultAction(a);
        button->setAutoRaise(true);
        row->addWidget(button);
    }
    auto label = [this, row](const QString& text) { row->addWidget(new QLabel(text, this)); };
    label(tr("fps"));
    fpsField_ = addField(QStringLiteral("fpsField"), &Timeline::setFps);
    row->addWidget(fpsField_);
    label(tr("Time"));
    timeField_ = addField(QStringLiteral("timeField"), &Timeline::typedTime);
    row->addWidget(timeField_);
    label(tr("Frame"));
    frameField_ = addField(QStringLiteral("frameField"), &Timeline::typedFrame);
    row->addWidget(frameField_);
    label(tr("Range"));
    startField_ = addField(QStringLiteral("rangeStartField"), &Timeline::typedStart);
    row->addWidget(startField_);
    endField_ = addField(QStringLiteral("rangeEndField"), &Timeline::typedEnd);
    row->addWidget(endField_);
    row->addStretch();

    bar_ = new TimelineBar(model_, this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(row);
    layout->addWidget(bar_);

    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &Timeline::tick);
    connect(play_, &QAction::triggered, this, &Timeline::setPlaying);
    connect(start_, &QAction::triggered, this, &Timeline::goToStart);
    connect(end_, &QAction::triggered, this, &Timeline::goToEnd);
    connect(back_, &QAction::triggered, this, [this] { stepFrames(-1); });
    connect(forward_, &QAction::triggered, this, [this] { stepFrames(1); });

    connect(&model_, &DocumentModel::documentReset, this, [this] { setPlaying(false); });
    connect(&model_, &DocumentModel::currentClipChanged, this, &Timeline::showContent);
    connect(&model_, &DocumentModel::currentGraphChanged, this, &Timeline::showContent);
    connect(&model_, &DocumentModel::documentChanged, this, &Timeline::documentChanged);
    connect(&model_, &DocumentModel::timeChanged, this, &Timeline::showTime);
    showContent();
}

// Each field applies only what the user typed: editingFinished also comes on focus loss,
// and setText clears isModified, so the rounded text shown never moves the time.
QLineEdit* Timeline::addField(const QString& name, void (Timeline::*apply)(double))
{
    auto* field = new QLineEdit(this);
    field->setObjectName(name);
    field->setFixedWidth(64);
    connect(field, &QLineEdit::editingFinished, this, [this, field, apply] {
        if (!field->isModified()) return;
        field->setModified(false);
        bool ok = false;
        const double v = parseNumber(field->text(), &ok);
        if (ok && std::isfinite(v)) (this->*apply)(v);
        updateFields();
    });
    return field;
}

void Timeline::showContent()
{
    const Clip* clip = model_.clip();
    fps_ = clip && clip->fps > 0 ? clip->fps : kDefaultFps;
    shown_ = kinema::editor::shownRange(model_.document(), model_.currentClip(), model_.currentGraph());
    range_ = shown_;
    updateFields();
    updateBar();
}

// An edit can change the duration: a play range that was the whole span stays the whole.
void Timeline::documentChanged()
{
    const PlayRange old = shown_;
    shown_ = kinema::editor::shownRange(model_.document(), model_.currentClip(), model_.currentGraph());
    if (shown_ == old) return;
    setPlayRange(range_ == old ? shown_ : range_);
}

void Timeline::setPlayRange(PlayRange range)
{
    const double start = clampTo(range.start, shown_);
    range_ = {start, std::max(start, clampTo(range.end, shown_))};
    updateFields();
    updateBar();
}

bool Timeline::isLooping() const { return loop_->isChecked(); }
void Timeline::setLooping(bool on) { loop_->setChecked(on); }

void Timeline::setFps(double fps)
{
    if (!(fps > 0) || !std::isfinite(fps)) return;
    fps_ = fps;
    updateFields();
    updateBar();
}

void Timeline::setPlaying(bool on)
{
    if (on && range_.length() <= 0) on = false;  // nothing to play
    play_->setChecked(on);
    play_->setText(on ? tr("Pause") : tr("Play"));
    play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    if (on == isPlaying()) return;
    if (on) {
        playFrom_ = lastPlayed_ = playStart(model_.time(), range_);
        clock_.start();
        timer_.start();
        model_.setTime(playFrom_);
    } else {
        timer_.stop();
    }
    emit playingChanged(on);
}

void Timeline::tick()
{
    const PlayPosition pos = playPosition(playFrom_, static_cast<double>(clock_.nsecsElapsed()) * 1e-9, range_, isLooping());
    lastPlayed_ = pos.time;
    model_.setTime(pos.time);
    if (pos.finished) setPlaying(false);
}

void Timeline::showTime(double t)
{
    // Someone else moved the time (a scrub, a step, the curve view): play on from there.
    if (isPlaying() && t != lastPlayed_) {
        playFrom_ = lastPlayed_ = t;
        clock_.start();
    }
    updateFields();
}

void Timeline::stepFrames(long frames) { model_.setTime(clampTo(kinema::editor::stepFrames(model_.time(), frames, fps_), range_)); }
void Timeline::goToStart() { model_.setTime(range_.start); }
void Timeline::goToEnd() { model_.setTime(range_.end); }

void Timeline::typedTime(double t) { model_.setTime(clampTo(t, shown_)); }
void Timeline::typedFrame(double frame) { model_.setTime(clampTo(frameTime(std::lround(frame), fps_), shown_)); }
void Timeline::typedStart(double t) { setPlayRange({t, range_.end}); }
void Timeline::typedEnd(double t) { setPlayRange({range_.start, t}); }

// A field the user is typing in keeps the typed text until it is applied.
void Timeline::updateFields()
{
    auto show = [](QLineEdit* field, const QString& text) {
        if (!field->isModified()) field->setText(text);
    };
    const double t = model_.time();
    show(fpsField_, QString::number(fps_, 'g', 6));
    show(timeField_, QString::number(t, 'f', 3));
    show(frameField_, QString::number(frameAt(t, fps_)));
    show(startField_, QString::number(range_.start, 'f', 3));
    show(endField_, QString::number(range_.end, 'f', 3));
}

void Timeline::updateBar() { bar_->setView(shown_, range_, fps_); }

}  // namespace kinema::editor
