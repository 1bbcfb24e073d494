#pragma once
// Help > Keyboard Shortcuts: every action of the window that has a shortcut, read from the
// actions themselves (each is declared once, with its shortcut), so the list cannot drift.
class QWidget;

namespace kinema::editor {

void showShortcuts(QWidget* window);

}  // namespace kinema::editor
