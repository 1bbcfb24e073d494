// The main window opens a document and lists its clips and tracks; a bad file is refused
// without losing the document that was open.
#include <QMessageBox>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include "editor/main_window.h"

using kinema::editor::MainWindow;

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void listsTheDemoClipsAndTracks()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        auto* tree = window.findChild<QTreeWidget*>();
        QVERIFY(tree);
        QCOMPARE(tree->topLevelItemCount(), 3);
        QCOMPARE(tree->topLevelItem(0)->text(0), QStringLiteral("nod"));
        QCOMPARE(tree->topLevelItem(0)->childCount(), 3);
        QCOMPARE(tree->topLevelItem(0)->child(0)->text(0), QStringLiteral("lower_arm · euler (XYZ)"));
        QCOMPARE(tree->topLevelItem(0)->child(0)->text(1), QStringLiteral("9"));
        QCOMPARE(tree->topLevelItem(2)->child(2)->text(0), QStringLiteral("bulb · .material.emissiveIntensity"));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("demo.kinema")));
    }

    void aBadFileKeepsTheOpenDocument()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        const kinema::Document before = window.history().current();
        // The refusal is a modal message box: close it as soon as it shows.
        QTimer::singleShot(0, [] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* box = qobject_cast<QMessageBox*>(w)) box->accept();
        });
        QVERIFY(!window.openFile(QStringLiteral("/nonexistent/lamp.kinema")));
        QVERIFY(window.history().current() == before);
        QCOMPARE(window.findChild<QTreeWidget*>()->topLevelItemCount(), 3);
    }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
