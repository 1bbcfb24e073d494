#include "editor/shortcuts.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMap>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace kinema::editor {

void showShortcuts(QWidget* window)
{
    QDialog dialog(window);
    dialog.setWindowTitle(QObject::tr("Keyboard Shortcuts"));
    auto* list = new QTreeWidget(&dialog);
    list->setColumnCount(2);
    list->setHeaderLabels({QObject::tr("Action"), QObject::tr("Shortcut")});
    list->setRootIsDecorated(false);
    QMap<QString, QString> rows;  // sorted by action name, one row per name
    for (QAction* a : window->findChildren<QAction*>()) {
        if (a->shortcuts().isEmpty() || a->text().isEmpty()) continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
        rows.insert(QString(a->text()).remove(QLatin1Char('&')).remove(QStringLiteral("…")), keys.join(QStringLiteral(", ")));
    }
    for (auto it = rows.cbegin(); it != rows.cend(); ++it) new QTreeWidgetItem(list, {it.key(), it.value()});
    list->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(list);
    layout->addWidget(buttons);
    dialog.resize(460, 520);
    dialog.exec();
}

}  // namespace kinema::editor
