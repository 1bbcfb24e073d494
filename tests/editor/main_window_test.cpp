// The main window opens a document and lists its clips and tracks; a bad file is refused
// without losing the document that was open.
#include <QMessageBox>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/main_window.h"
#include "editor/outliner.h"
#include "model/history.h"
#include "model/edits.h"

using kinema::editor::MainWindow;
using kinema::editor::Outliner;

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void theOutlinerListsTheDemoClipsGraphsAndNodes()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        Outliner* outliner = window.outliner();
        QTreeWidgetItem* clips = outliner->section(Outliner::ClipItem);
        QCOMPARE(clips->childCount(), 3);  // resources/demo.kinema's clips, in file order
        QCOMPARE(clips->child(0)->text(0), QStringLiteral("nod"));
        QCOMPARE(clips->child(1)->text(0), QStringLiteral("look_around"));
        QCOMPARE(clips->child(2)->text(0), QStringLiteral("switch_on"));
        QCOMPARE(outliner->section(Outliner::GraphItem)->childCount(), 2);
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("demo.kinema")));
    }

    void aBadFileKeepsTheOpenDocument()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        const kinema::Document before = window.history().current();
        // The refusal is a modal message box: close it as soon as it shows (the file is read
        // off the GUI thread first, so keep looking until it does).
        QTimer closer;
        QString shown;
        QObject::connect(&closer, &QTimer::timeout, [&] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) {
                    shown = box->text();
                    box->accept();
                }
        });
        closer.start(10);
        QVERIFY(!window.openFile(QStringLiteral("/nonexistent/lamp.kinema")));
        QVERIFY2(shown.contains(QStringLiteral("/nonexistent/lamp.kinema")), qPrintable(shown));  // names the file
        QVERIFY(window.history().current() == before);
        QCOMPARE(window.outliner()->section(Outliner::ClipItem)->childCount(), 3);
    }

    void selectingAClipShowsItsCurves()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        kinema::editor::CurveView* view = window.curveEditor()->view();
        const kinema::Document& doc = window.history().current();
        QCOMPARE(view->clip(), doc.clips[0]->id);
        QTreeWidget* tree = window.outliner()->tree();
        tree->setCurrentItem(window.outliner()->section(Outliner::ClipItem)->child(2));  // switch_on
        QCOMPARE(view->clip(), doc.clips[2]->id);
        QVERIFY(doc.clips[2]->id != doc.clips[0]->id);
        QCOMPARE(view->channels().size(), std::size_t(10));  // translation 3, scale 3, property 1, translation 3
    }

    void editMenuUndoesAndTheTitleFollowsTheCleanMarker()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const kinema::Document before = window.history().current();
        kinema::editor::CurveView* view = window.curveEditor()->view();
        kinema::editor::Selection s;
        s.add({0, 1, kinema::editor::KeyPart::Key});
        view->setSelection(s);
        QTest::keyClick(view, Qt::Key_3);  // flat tangents
        QVERIFY(!(window.history().current() == before));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("demo.kinema*")));
        QAction* undo = nullptr;
        for (QAction* a : window.findChildren<QAction*>())
            if (a->shortcut() == QKeySequence(QKeySequence::Undo)) undo = a;
        QVERIFY(undo && undo->isEnabled());
        QCOMPARE(undo->text(), QStringLiteral("&Undo Set tangent mode"));
        undo->trigger();
        QVERIFY(window.history().current() == before);
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("demo.kinema —")));
        QVERIFY(!undo->isEnabled());
        window.redo();
        QCOMPARE(kinema::curveAt(window.history().current(), {0, 0, 0}).keys[1].tangentMode, kinema::TangentMode::Flat);
    }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
