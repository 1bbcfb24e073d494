// The editor as an application (editor/main_window_files.cpp): the unsaved-changes prompt,
// autosave and recovery after a SIGKILL, opening a glTF, Import Clips Into, and Export
// through its dialog. Dialogs are answered by clicking their buttons, as a user would.
#include <QApplication>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMenu>
#include <QRadioButton>
#include <QMimeData>
#include <QProgressDialog>
#include <QThread>
#include <QUrl>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <csignal>
#include <functional>

#include "demo_document.h"
#include "editor/background_job.h"
#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/export_dialog.h"
#include "editor/main_window.h"
#include "editor/recovery.h"
#include "editor/settings_dialog.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/edits.h"
#include "model/history.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
const QString kDemo = QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema");
const QString kBox = QStringLiteral(KINEMA_SHARED_DIR "/assets/khronos-samples/BoxAnimated.glb");

// Runs `answer` on the first visible top-level widget of type W as soon as one shows
// (modal dialogs run their own event loop, so this polls from a timer).
template <class W>
class Answer {
public:
    explicit Answer(std::function<void(W*)> answer) : answer_(std::move(answer))
    {
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<W*>(w); d && d->isVisible() && !done_) {
                    done_ = true;
                    answer_(d);
                    return;
                }
        });
        timer_.start(10);
    }
    bool answered() const { return done_; }

private:
    std::function<void(W*)> answer_;
    QTimer timer_;
    bool done_ = false;
};

void click(QMessageBox* box, QMessageBox::StandardButton which) { QTest::mouseClick(box->button(which), Qt::LeftButton); }

// The edits the child makes, done here with the model's own edits: the expected document.
Document editedDemo()
{
    Document doc = test::demoDocument();
    doc = setTangentMode(doc, {0, 0, 0}, 1, TangentMode::Flat);
    doc = setClipDuration(doc, 0, 3.25);
    return doc;
}

// Child mode: a real editor window that gets edits through its GUI and keeps running, with
// autosave every 0.1 s, until the parent kills it.
int runChild(int argc, char** argv, const QString& folder)
{
    QApplication app(argc, argv);
    MainWindow window(nullptr, folder);
    window.setAutosaveSeconds(0.1);
    window.show();
    if (!window.openFile(kDemo)) return 3;
    CurveView* view = window.curveEditor()->view();
    Selection s;
    s.add({0, 1, KeyPart::Key});
    view->setSelection(s);
    QTest::keyClick(view, Qt::Key_3);  // flat tangents on key 1 of the first channel
    window.model().push(setClipDuration(window.model().document(), 0, 3.25), "Set clip duration");
    std::printf("EDITED\n");
    std::fflush(stdout);
    return app.exec();
}
}  // namespace

class ApplicationTest : public QObject {
    Q_OBJECT

    QTemporaryDir dir;

    // A window with the demo open and one edit made.
    void openAndEdit(MainWindow& window)
    {
        QVERIFY(window.openFile(kDemo));
        window.model().push(setClipDuration(window.model().document(), 0, 9), "Set clip duration");
        QVERIFY(window.model().isModified());
    }

private slots:
    void init() { QSettings().clear(); }

    void cancelKeepsTheDocumentAndTheWindow()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-cancel")));
        window.show();
        openAndEdit(window);
        const Document before = window.model().document();
        Answer<QMessageBox> cancel([](QMessageBox* box) { click(box, QMessageBox::Cancel); });
        QVERIFY(!window.close());
        QVERIFY(cancel.answered());
        QVERIFY(window.isVisible());
        QVERIFY(window.model().document() == before);
        QVERIFY(window.model().isModified());
        // New and Open ask too, and Cancel keeps everything there as well.
        Answer<QMessageBox> cancelOpen([](QMessageBox* box) { click(box, QMessageBox::Cancel); });
        QVERIFY(!window.openFile(kBox));
        QVERIFY(cancelOpen.answered());
        QVERIFY(window.model().document() == before);
    }

    void discardQuits()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-discard")));
        window.show();
        openAndEdit(window);
        Answer<QMessageBox> discard([](QMessageBox* box) { click(box, QMessageBox::Discard); });
        QVERIFY(window.close());
        QVERIFY(discard.answered());
        QVERIFY(!window.isVisible());
        // The file on disk is the demo as it was.
        QVERIFY(loadKinema(kDemo.toStdString()).clips[0]->duration != 9);
    }

    void saveWritesTheFileThenQuits()
    {
        const QString path = dir.filePath(QStringLiteral("saved.kinema"));
        QVERIFY(QFile::copy(kDemo, path));
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-save")));
        window.show();
        QVERIFY(window.openFile(path));
        window.model().push(setClipDuration(window.model().document(), 0, 9), "Set clip duration");
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("saved.kinema*")));
        const Document edited = window.model().document();
        Answer<QMessageBox> save([](QMessageBox* box) { click(box, QMessageBox::Save); });
        QVERIFY(window.close());
        QVERIFY(save.answered());
        QVERIFY(loadKinema(path.toStdString()) == edited);
        QCOMPARE(loadKinema(path.toStdString()).clips[0]->duration, 9.0);
    }

    void recoveryRestoresWhatAKilledEditorHadEdited()
    {
        const QString folder = dir.filePath(QStringLiteral("rec-kill"));
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("KINEMA_TEST_CHILD"), folder);
        child.setProcessEnvironment(env);
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), QStringList());
        QVERIFY(child.waitForStarted(10000));
        QByteArray out;
        QTRY_VERIFY_WITH_TIMEOUT((out += child.readAllStandardOutput()).contains("EDITED"), 30000);
        // Autosave runs every 0.1 s: wait until it has written the edited document.
        const Document expected = editedDemo();
        const QString file = folder + QStringLiteral("/recovery-%1.kinema").arg(child.processId());
        const QString meta = folder + QStringLiteral("/recovery-%1.json").arg(child.processId());
        // The .json is written just after the .kinema: wait for both, or the kill may fall
        // between the two writes (then the work is offered as untitled; see the next test).
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(file) && QFile::exists(meta) && [&] {
            try {
                return loadKinema(file.toStdString()) == expected;
            } catch (const std::exception&) {
                return false;
            }
        }(), 20000);
        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        MainWindow window(nullptr, folder);
        QCOMPARE(window.recovery().orphans().size(), std::size_t(1));
        Answer<QMessageBox> restore([](QMessageBox* box) {
            QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("restore")), Qt::LeftButton);
        });
        QVERIFY(window.offerRecovery());
        QVERIFY(window.model().document() == expected);
        QVERIFY(window.model().isModified());  // restored work is not saved yet
        QCOMPARE(window.model().path(), kDemo);
        QVERIFY(window.recovery().orphans().empty());  // taken over, not offered again
        Answer<QMessageBox> discard([](QMessageBox* box) { click(box, QMessageBox::Discard); });
        QVERIFY(window.close());
        QVERIFY(!QFile::exists(window.recovery().documentFile()));  // a clean quit removes it
    }

    void aRecoveryDocumentWithoutItsMetaIsStillOffered()
    {
        // An editor killed between writing recovery-<pid>.kinema and its .json.
        const QString folder = dir.filePath(QStringLiteral("rec-nometa"));
        const Recovery dead(folder, 999999998);  // no such process
        dead.write(toKinemaJson(editedDemo()), kDemo);
        QVERIFY(QFile::remove(folder + QStringLiteral("/recovery-999999998.json")));
        MainWindow window(nullptr, folder);
        QCOMPARE(window.recovery().orphans().size(), std::size_t(1));
        Answer<QMessageBox> restore([](QMessageBox* box) {
            QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("restore")), Qt::LeftButton);
        });
        QVERIFY(window.offerRecovery());
        QVERIFY(window.model().document() == editedDemo());
        QVERIFY(window.model().path().isEmpty());  // its own file is not known: Save asks
        QVERIFY(window.model().isModified());
    }

    void discardingARecoveryRemovesIt()
    {
        const QString folder = dir.filePath(QStringLiteral("rec-orphan"));
        const Recovery dead(folder, 999999999);  // no such process
        dead.write(toKinemaJson(editedDemo()), kDemo);
        MainWindow window(nullptr, folder);
        Answer<QMessageBox> discard([](QMessageBox* box) {
            QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("discard")), Qt::LeftButton);
        });
        QVERIFY(!window.offerRecovery());
        QVERIFY(!QFile::exists(dead.documentFile()));
        QVERIFY(window.model().document().clips.empty());
    }

    void opensAGlbAsAnUntitledImport()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-glb")));
        QVERIFY(window.openFile(kBox));
        Document expected = importGltf(kBox.toStdString()).doc;
        assignMissingIds(expected);
        QVERIFY(window.model().document() == expected);
        QVERIFY(window.model().path().isEmpty());  // Save asks where its .kinema goes
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("BoxAnimated.glb (imported)")));
    }

    void importIntoAddsTheClipsAsOneUndoStep()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-into")));
        QVERIFY(window.openFile(kDemo));
        const Document before = window.model().document();
        // The demo into itself: every node name matches, every clip name is taken.
        QVERIFY(window.importInto(kDemo));
        const Document& after = window.model().document();
        QCOMPARE(after.clips.size(), before.clips.size() * 2);
        for (std::size_t c = 0; c < before.clips.size(); ++c) {
            const Clip& copy = *after.clips[before.clips.size() + c];
            QCOMPARE(copy.name, before.clips[c]->name + "_1");
            QCOMPARE(copy.tracks.size(), before.clips[c]->tracks.size());
            for (std::size_t t = 0; t < copy.tracks.size(); ++t) {
                QVERIFY(copy.tracks[t]->curves == before.clips[c]->tracks[t]->curves);
                QVERIFY(copy.tracks[t]->rotation == before.clips[c]->tracks[t]->rotation);
            }
        }
        QCOMPARE(window.model().history().size(), std::size_t(2));
        window.undo();
        QVERIFY(window.model().document() == before);
    }

    void exportThroughTheDialogWritesTheFileAndShowsTheReport()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-export")));
        QVERIFY(window.openFile(kDemo));
        const QString out = dir.filePath(QStringLiteral("lamp.glb"));
        Answer<ExportDialog> fill([&](ExportDialog* d) {
            d->modeBox()->setCurrentIndex(1);  // linear
            d->fpsBox()->setValue(60);
            d->outputField()->setText(out);
            auto* buttons = d->findChild<QDialogButtonBox*>();
            QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        window.exportDocument();
        QVERIFY(fill.answered());
        QVERIFY(QFile::exists(out));
        QVERIFY(QDir(dir.path()).entryList({QStringLiteral(".kinema-export-*")}, QDir::Dirs | QDir::Hidden).isEmpty());
        QPlainTextEdit* report = nullptr;
        for (QWidget* w : QApplication::topLevelWidgets())
            if (w->objectName() == QStringLiteral("reportWindow") && w->isVisible()) report = w->findChild<QPlainTextEdit*>();
        QVERIFY(report);
        const QString text = report->toPlainText();
        QVERIFY2(text.startsWith(QStringLiteral("wrote ") + out), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("clip \"nod\" node")) && text.contains(QStringLiteral("keys LINEAR")), qPrintable(text));
        // 60 fps linear over the 2 s "nod" clip: keys at every 1/60 s, both ends included.
        const Document back = importGltf(out.toStdString()).doc;
        QCOMPARE(back.clips.size(), window.model().document().clips.size());
        const Track& first = *back.clips[0]->tracks[0];
        const std::size_t keys = first.kind == TrackKind::QuatRotation ? first.rotation->keys.size() : first.curves[0]->keys.size();
        QCOMPARE(keys, static_cast<std::size_t>(std::lround(window.model().document().clips[0]->duration * 60)) + 1);
    }

    void settingsTakeEffectAndAreKept()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-settings")));
        QVERIFY(window.openFile(kDemo));
        QVERIFY(window.curveEditor()->view()->eulerInDegrees());
        Answer<SettingsDialog> set([](SettingsDialog* d) {
            d->rotationUnitBox()->setCurrentIndex(1);  // radians
            d->navigationBox()->setCurrentIndex(1);    // Maya
            d->autosaveBox()->setValue(5);
            QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        window.findChild<QAction*>(QStringLiteral("settingsAction"))->trigger();
        QVERIFY(set.answered());
        QVERIFY(!window.curveEditor()->view()->eulerInDegrees());
        QVERIFY(window.curveEditor()->view()->navigation() == Navigation::Maya);
        const EditorSettings kept = EditorSettings::load();
        QCOMPARE(kept.autosaveSeconds, 5.0);
        QVERIFY(!kept.eulerInDegrees && kept.mayaNavigation);
        // A new window starts with them.
        MainWindow next(nullptr, dir.filePath(QStringLiteral("rec-settings2")));
        QVERIFY(!next.curveEditor()->view()->eulerInDegrees());
    }

    void layoutIsRestoredAndResetLayoutBringsBackTheDefault()
    {
        {
            MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-layout")));
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QDockWidget* history = window.findChild<QDockWidget*>(QStringLiteral("historyDock"));
            QVERIFY(history && history->isVisible());
            history->toggleViewAction()->trigger();  // View > History
            QVERIFY(!history->isVisible());
            QVERIFY(window.close());
        }
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-layout2")));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QDockWidget* history = window.findChild<QDockWidget*>(QStringLiteral("historyDock"));
        QVERIFY(!history->isVisible());  // as it was left
        window.resetLayout();
        QVERIFY(history->isVisible());
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) QVERIFY2(!dock->isHidden(), qPrintable(dock->objectName()));
    }

    void bakingAGraphThroughTheDialogExportsItsClip()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-bake")));
        QVERIFY(window.openFile(kDemo));
        const QString out = dir.filePath(QStringLiteral("performance.glb"));
        Answer<ExportDialog> fill([&](ExportDialog* d) {
            QTest::mouseClick(d->bakeGraphButton(), Qt::LeftButton);
            d->graphBox()->setCurrentIndex(d->graphBox()->findText(QStringLiteral("lamp_performance")));
            d->fpsBox()->setValue(30);
            d->outputField()->setText(out);
            QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        window.exportDocument();
        QVERIFY(fill.answered());
        const Document back = importGltf(out.toStdString()).doc;
        QCOMPARE(back.clips.size(), std::size_t(1));  // the graph, baked into one clip
        QCOMPARE(back.clips[0]->name, std::string("lamp_performance"));
        QVERIFY(window.model().document().clips.size() == 3);  // the document is not changed by an export
    }

    void openedFilesAreRecent()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-recent")));
        QVERIFY(window.openFile(kDemo));
        QVERIFY(window.openFile(kBox));
        const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
        QCOMPARE(recent.value(0), QFileInfo(kBox).absoluteFilePath());  // newest first
        QCOMPARE(recent.value(1), QFileInfo(kDemo).absoluteFilePath());
        QMenu* menu = window.findChild<QMenu*>(QStringLiteral("recentMenu"));
        QVERIFY(menu);
        emit menu->aboutToShow();
        QCOMPARE(menu->actions().value(0)->text(), QStringLiteral("BoxAnimated.glb"));
        // demo.kinema again; the imported glb is unsaved work, so Open asks first.
        Answer<QMessageBox> discard([](QMessageBox* box) { click(box, QMessageBox::Discard); });
        menu->actions().value(1)->trigger();
        QVERIFY(discard.answered());
        QCOMPARE(window.model().path(), QFileInfo(kDemo).absoluteFilePath());
    }

    void droppingAFileOpensIt()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-drop")));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(kBox)});
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &drop);
        QTRY_VERIFY(window.windowTitle().startsWith(QStringLiteral("BoxAnimated.glb (imported)")));
        QCOMPARE(window.model().document().clips[0]->name, std::string("animation_0"));
        // Something Kinema does not open is not taken.
        QMimeData other;
        other.setUrls({QUrl::fromLocalFile(dir.filePath(QStringLiteral("notes.txt")))});
        QDragEnterEvent refused(QPoint(50, 50), Qt::CopyAction, &other, Qt::LeftButton, Qt::NoModifier);
        refused.ignore();
        QApplication::sendEvent(&window, &refused);
        QVERIFY(!refused.isAccepted());
    }

    void cancellingALongJobLeavesEverythingAsItWas()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-cancel-job")));
        window.show();
        // A job that would run for 10 s unless cancelled: Cancel on its progress dialog.
        Answer<QProgressDialog> cancel([](QProgressDialog* p) { QTest::mouseClick(p->findChild<QPushButton*>(), Qt::LeftButton); });
        QElapsedTimer clock;
        clock.start();
        const std::optional<int> result = runInBackground<int>(&window, QStringLiteral("Working"), [](const std::atomic<bool>& cancelled) {
            for (int i = 0; i < 1000 && !cancelled; ++i) QThread::msleep(10);
            return 42;
        });
        QVERIFY(cancel.answered());
        QVERIFY(!result);
        QVERIFY(clock.elapsed() < 5000);
        // A job that finishes gives its value; one that throws rethrows on the GUI thread.
        QCOMPARE(runInBackground<int>(&window, QStringLiteral("Quick"), [](const std::atomic<bool>&) { return 7; }), std::optional<int>(7));
        bool thrown = false;
        try {
            runInBackground<int>(&window, QStringLiteral("Failing"), [](const std::atomic<bool>&) -> int { throw std::runtime_error("walk.glb: accessor 7: bad"); });
        } catch (const std::runtime_error& e) {
            thrown = std::string(e.what()) == "walk.glb: accessor 7: bad";
        }
        QVERIFY(thrown);
    }

    void aFailedExportSaysWhyAndWritesNothing()
    {
        MainWindow window(nullptr, dir.filePath(QStringLiteral("rec-fail")));
        QVERIFY(window.openFile(kDemo));
        const QString out = dir.filePath(QStringLiteral("no/such/folder/lamp.glb"));
        Answer<ExportDialog> fill([&](ExportDialog* d) {
            d->outputField()->setText(out);
            QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        QString message;
        Answer<QMessageBox> error([&](QMessageBox* box) {
            message = box->text();
            box->accept();
        });
        const Document before = window.model().document();
        window.exportDocument();
        QVERIFY(error.answered());
        QVERIFY2(message.contains(out), qPrintable(message));
        QVERIFY(!QFile::exists(out));
        QVERIFY(window.model().document() == before);
    }
};

int main(int argc, char** argv)
{
    const QByteArray child = qgetenv("KINEMA_TEST_CHILD");
    if (!child.isEmpty()) return runChild(argc, argv, QString::fromLocal8Bit(child));
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("KinemaTests"));
    QApplication::setApplicationName(QStringLiteral("application_test"));
    ApplicationTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "application_test.moc"
