#pragma once
// A view's actions, each declared once with its shortcuts: its context menu shows them and
// its key handling triggers them (triggerShortcut), so the two can never disagree. Keys are
// matched in the view's keyPressEvent rather than by QShortcut, so they work wherever the
// key event goes (the view need not hold the focus) and never fire twice.
#include <QAction>
#include <QWidget>
#include <QKeySequence>

#include <initializer_list>
#include <utility>
#include <vector>

class QKeyEvent;

namespace kinema::editor {

class ViewActions {
public:
    explicit ViewActions(QWidget* owner) : owner_(owner) {}

    template <class Slot>
    QAction* add(const QString& text, std::initializer_list<QKeySequence> keys, Slot&& slot)
    {
        auto* a = new QAction(text, owner_);
        a->setShortcuts(QList<QKeySequence>(keys));
        a->setShortcutContext(Qt::WidgetShortcut);  // never a window shortcut: these keys are the view's
        QObject::connect(a, &QAction::triggered, owner_, std::forward<Slot>(slot));
        all_.push_back(a);
        return a;
    }
    // Triggers the enabled action whose shortcut is the pressed key; false if there is none.
    bool triggerShortcut(const QKeyEvent* event) const;
    const std::vector<QAction*>& all() const { return all_; }

private:
    QWidget* owner_;
    std::vector<QAction*> all_;
};

}  // namespace kinema::editor
