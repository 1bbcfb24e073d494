#include "editor/timeline_bar.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>

#include "editor/document_model.h"
#include "editor/timeline_content.h"

namespace kinema::editor {

namespace {
constexpr double kMargin = 12;       // pixels each side, so the ends' ticks and playhead show
constexpr double kMinTickSpacing = 5;
constexpr double kMinLabelSpacing = 48;
constexpr int kRulerHeight = 16;     // frame labels above, ticks and keys below
}  // namespace

TimelineBar::TimelineBar(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    setFocusPolicy(Qt::StrongFocus);  // so the Timeline's shortcuts work after a click here
    setMinimumHeight(40);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    connect(&model_, &DocumentModel::timeChanged, this, qOverload<>(&QWidget::update));
    connect(&model_, &DocumentModel::documentChanged, this, &TimelineBar::updateTicks);
    connect(&model_, &DocumentModel::documentReset, this, &TimelineBar::updateTicks);
    connect(&model_, &DocumentModel::currentClipChanged, this, &TimelineBar::updateTicks);
    connect(&model_, &DocumentModel::currentGraphChanged, this, &TimelineBar::updateTicks);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, &TimelineBar::updateTicks);
    updateTicks();
}

QSize TimelineBar::sizeHint() const { return {600, 44}; }

void TimelineBar::setView(PlayRange shown, PlayRange play, double fps)
{
    shown_ = shown;
    play_ = play;
    fps_ = fps;
    update();
}

// A graph has no keys of its own: it shows none.
void TimelineBar::updateTicks()
{
    keyTicks_.clear();
    if (model_.currentGraph() == 0) keyTicks_ = keyTimes(model_.document(), model_.currentClip(), model_.selectedNodes());
    update();
}

double TimelineBar::xOf(double t) const
{
    const double len = shown_.length();
    if (len <= 0) return kMargin;
    return kMargin + (t - shown_.start) / len * (width() - 2 * kMargin);
}

double TimelineBar::timeAt(double x) const
{
    const double w = width() - 2 * kMargin;
    if (w <= 0) return shown_.start;
    return shown_.start + (x - kMargin) / w * shown_.length();
}

void TimelineBar::scrubTo(double x) { model_.setTime(clampTo(snapToFrame(timeAt(x), fps_), shown_)); }

void TimelineBar::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
    scrubTo(event->position().x());
}

void TimelineBar::mouseMoveEvent(QMouseEvent* event)
{
    if (!(event->buttons() & Qt::LeftButton)) return QWidget::mouseMoveEvent(event);
    scrubTo(event->position().x());
}

void TimelineBar::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Base));
    const double h = height();
    const double y0 = kRulerHeight;

    // Outside the play range is dimmed.
    const QRectF span(QPointF(xOf(shown_.start), y0), QPointF(xOf(shown_.end), h));
    p.fillRect(span, pal.color(QPalette::AlternateBase));
    p.fillRect(QRectF(QPointF(xOf(play_.start), y0), QPointF(xOf(play_.end), h)), pal.color(QPalette::Midlight));

    // Frame ticks, longer and labelled every few.
    const double ppf = (width() - 2 * kMargin) / std::max(shown_.length(), 1e-9) / fps_;
    const long step = tickStep(ppf, kMinTickSpacing);
    const long labelStep = tickStep(ppf, kMinLabelSpacing);
    const long last = frameAt(shown_.end, fps_);
    p.setPen(pal.color(QPalette::Mid));
    const long first = frameAt(shown_.start, fps_);
    for (long f = first / step * step; f <= last && shown_.length() > 0; f += step) {
        if (f < first) continue;
        const double x = xOf(frameTime(f, fps_));
        const bool major = f % labelStep == 0;
        p.drawLine(QPointF(x, y0), QPointF(x, y0 + (major ? 8 : 4)));
        if (major) p.drawText(QRectF(x - 30, 0, 60, kRulerHeight), Qt::AlignCenter, QString::number(f));
    }

    // Keys: small diamonds along the bottom.
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(230, 180, 40));
    const double ky = h - 9;
    for (double t : keyTicks_) {
        const double x = xOf(t);
        const QPointF diamond[4] = {{x, ky - 5}, {x + 4, ky}, {x, ky + 5}, {x - 4, ky}};
        p.drawPolygon(diamond, 4);
    }

    // The playhead.
    const double x = xOf(model_.time());
    p.setPen(QPen(QColor(220, 60, 60), 2));
    p.drawLine(QPointF(x, y0), QPointF(x, h));
}

}  // namespace kinema::editor
