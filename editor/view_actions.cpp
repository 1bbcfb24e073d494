#include "editor/view_actions.h"

#include <QKeyEvent>

namespace kinema::editor {

bool ViewActions::triggerShortcut(const QKeyEvent* event) const
{
    const QKeySequence pressed(event->keyCombination());
    for (QAction* a : all_)
        if (a->isEnabled() && a->shortcuts().contains(pressed)) {
            a->trigger();
            return true;
        }
    return false;
}

}  // namespace kinema::editor
