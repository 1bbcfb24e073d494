// The Problems panel lists diagnose()'s findings, selects what a finding names, and fixes
// them as one undo step each. Every expectation is computed here from the document (dot
// products, degrees to radians by hand), not read back from the repair's own report.
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QTimer>
#include <QPushButton>
#include <QStatusBar>
#include <QTreeWidget>
#include <QtTest>

#include <cmath>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/main_window.h"
#include "model/history.h"
#include "editor/problems_panel.h"
#include "io/kinema_file.h"
#include "model/diagnose.h"
#include "model/edits.h"

using kinema::editor::MainWindow;
using kinema::editor::ProblemsPanel;
using namespace kinema;

namespace {
constexpr double kPi = 3.14159265358979323846;

Quat aboutY(double degrees)
{
    const double h = degrees * kPi / 360;
    return {0, std::sin(h), 0, std::cos(h)};
}

Scene threeNodes()
{
    Scene scene;
    Node a;
    a.id = 1;
    a.name = "hips";
    Node b;
    b.id = 2;
    b.name = "head";
    Node c;
    c.id = 3;
    c.name = "tail";
    scene.nodes = {a, b, c};
    return scene;
}

// LINEAR quaternion keys 45° apart about Y with the last two stored negated: one sign flip,
// at key 2 (t = 2); key 3 agrees with key 2, so only a fix that follows the chain is right.
Track flippedQuatTrack(NodeId node)
{
    Track q = makeTrack(node, TrackKind::QuatRotation);
    QuatCurve qc;
    qc.interpolation = Interpolation::Linear;
    qc.keys = {QuatKey{0, aboutY(0), {}, {}}, QuatKey{1, aboutY(45), {}, {}}, QuatKey{2, -aboutY(90), {}, {}},
               QuatKey{3, -aboutY(135), {}, {}}};
    q.rotation = qc;
    return q;
}

Curve linearCurve(std::initializer_list<std::pair<double, double>> keys)
{
    Curve c;
    for (auto [t, v] : keys) {
        Key k;
        k.time = t;
        k.value = v;
        k.interpolation = Interpolation::Linear;
        c.keys.push_back(k);
    }
    return c;
}

// Euler XYZ with x 0, 30, -30, 0 over 3 s: degrees stored as radians (ROTATION-REPAIR.md's example).
Track degreesTrack(NodeId node)
{
    Track e = makeTrack(node, TrackKind::EulerRotation);
    e.curves[0] = linearCurve({{0, 0}, {1, 30}, {2, -30}, {3, 0}});
    return e;
}

// Euler XYZ whose Y passes through 90° at t = 1: a gimbal finding, which has no fix.
Track gimbalTrack(NodeId node)
{
    Track e = makeTrack(node, TrackKind::EulerRotation);
    e.curves[1] = linearCurve({{0, 0}, {1, kPi / 2}, {2, 0.2}});
    return e;
}

Document makeDoc(std::initializer_list<std::vector<Track>> clips)
{
    Document doc;
    doc.scene = threeNodes();
    int n = 0;
    for (const auto& tracks : clips) {
        Clip clip;
        clip.name = "clip" + std::to_string(n++);
        clip.duration = 3;
        for (const Track& t : tracks) clip.tracks.push_back(t);
        doc = addClip(doc, clip);
    }
    return doc;
}

// Opens `doc` in the window through a .kinema file, as a user would.
bool open(MainWindow& window, const Document& doc, const QString& name)
{
    const QString path = QDir::temp().filePath(name + QStringLiteral(".kinema"));
    saveKinema(doc, path.toStdString());
    return window.openFile(path);
}

std::vector<std::size_t> findingsOf(const ProblemsPanel& panel, const std::string& kind)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < panel.findings().size(); ++i)
        if (panel.findings()[i].kind == kind) out.push_back(i);
    return out;
}

std::vector<double> dots(const Document& doc, TrackRef ref)
{
    const auto& keys = doc.clips[ref.clip]->tracks[ref.track]->rotation->keys;
    std::vector<double> out;
    for (std::size_t k = 1; k < keys.size(); ++k) out.push_back(dot(keys[k - 1].value, keys[k].value));
    return out;
}
}  // namespace

class ProblemsPanelTest : public QObject {
    Q_OBJECT
private slots:
    void listsASignFlipWithItsKeyTimes()
    {
        MainWindow window;
        QVERIFY(open(window, makeDoc({{flippedQuatTrack(1)}}), QStringLiteral("flip")));
        ProblemsPanel* panel = window.problemsPanel();
        const auto flips = findingsOf(*panel, "quaternion-sign-flip");
        QCOMPARE(flips.size(), std::size_t(1));
        const Finding& f = panel->findings()[flips[0]];
        QCOMPARE(f.keys, std::vector<std::size_t>{2});
        QCOMPARE(f.times, std::vector<double>{2.0});
        QVERIFY(f.track == (TrackRef{0, 0}));
        QTreeWidgetItem* row = panel->list()->topLevelItem(static_cast<int>(flips[0]));
        QCOMPARE(row->text(ProblemsPanel::kKind), QStringLiteral("quaternion-sign-flip"));
        QCOMPARE(row->text(ProblemsPanel::kSeverity), QStringLiteral("info"));  // LINEAR: slerp takes the short way
        QCOMPARE(row->text(ProblemsPanel::kClip), QStringLiteral("clip0"));
        QCOMPARE(row->text(ProblemsPanel::kNode), QStringLiteral("hips (0)"));
        QCOMPARE(row->text(ProblemsPanel::kTimes), QStringLiteral("2"));
        QCOMPARE(row->text(ProblemsPanel::kFix), QStringLiteral("hemisphere"));
        QVERIFY(!row->icon(ProblemsPanel::kSeverity).isNull());
    }

    void fixMakesTheHemisphereContinuousAndUndoRestoresIt()
    {
        MainWindow window;
        const Document original = makeDoc({{degreesTrack(2), flippedQuatTrack(1), flippedQuatTrack(3)}});
        QVERIFY(open(window, original, QStringLiteral("fix")));
        ProblemsPanel* panel = window.problemsPanel();
        const std::vector<double> before = dots(window.history().current(), {0, 1});
        QVERIFY(before[1] < 0);  // the test document really has the flip
        const auto flip = findingsOf(*panel, "quaternion-sign-flip");
        QCOMPARE(flip.size(), std::size_t(2));
        QVERIFY(panel->findings()[flip[0]].track == (TrackRef{0, 1}));
        panel->selectFinding(flip[0]);
        QVERIFY(panel->fixButton()->isEnabled());
        const std::size_t entries = window.history().size();
        QTest::mouseClick(panel->fixButton(), Qt::LeftButton);

        QCOMPARE(window.history().size(), entries + 1);
        QCOMPARE(QString::fromStdString(window.history().undoLabel()), QStringLiteral("Fix quaternion-sign-flip"));
        for (double d : dots(window.history().current(), {0, 1})) QVERIFY2(d >= 0, qPrintable(QString::number(d)));
        // The rotations are the same (q and -q), so each key is ± the original.
        const auto& fixed = window.history().current().clips[0]->tracks[1]->rotation->keys;
        QCOMPARE(fixed[3].value.w, aboutY(135).w);
        // Limited to that track: the other quaternion track keeps its flip, the Euler track
        // its degrees-as-radians finding, both untouched.
        const auto left = findingsOf(*panel, "quaternion-sign-flip");
        QCOMPARE(left.size(), std::size_t(1));
        QVERIFY(panel->findings()[left[0]].track == (TrackRef{0, 2}));
        QVERIFY(*window.history().current().clips[0]->tracks[2] == *original.clips[0]->tracks[2]);
        QCOMPARE(findingsOf(*panel, "degrees-as-radians").size(), std::size_t(1));
        QVERIFY(*window.history().current().clips[0]->tracks[0] == *original.clips[0]->tracks[0]);
        // The report names the track and how many keys changed (keys 2 and 3).
        const QString status = window.statusBar()->currentMessage();
        QVERIFY2(status.contains(QStringLiteral("track 1")) && status.contains(QStringLiteral("hemisphere")) &&
                     status.contains(QStringLiteral("2 keys changed, 0 added")),
                 qPrintable(status));
        QCOMPARE(panel->findChild<QLabel*>(QStringLiteral("fixReport"))->text().isEmpty(), false);

        window.undo();
        QVERIFY(window.history().current() == original);
        QCOMPARE(findingsOf(*panel, "quaternion-sign-flip").size(), std::size_t(2));
    }

    void fixAllIsOneUndoStep()
    {
        MainWindow window;
        const Document original = makeDoc({{degreesTrack(2), flippedQuatTrack(1)}, {gimbalTrack(2)}});
        QVERIFY(open(window, original, QStringLiteral("fixall")));
        ProblemsPanel* panel = window.problemsPanel();
        QCOMPARE(findingsOf(*panel, "degrees-as-radians").size(), std::size_t(1));
        QCOMPARE(findingsOf(*panel, "quaternion-sign-flip").size(), std::size_t(1));
        QVERIFY(panel->fixAllButton()->isEnabled());
        const std::size_t entries = window.history().size();
        QTest::mouseClick(panel->fixAllButton(), Qt::LeftButton);
        QCOMPARE(window.history().size(), entries + 1);
        QCOMPARE(QString::fromStdString(window.history().undoLabel()), QStringLiteral("Fix all"));
        const Document& doc = window.history().current();
        // 30 degrees, by hand: 0.5235987755982988 rad.
        const Curve& x = *doc.clips[0]->tracks[0]->curves[0];
        QCOMPARE(x.keys[1].value, 30 * kPi / 180);
        QCOMPARE(x.keys[2].value, -30 * kPi / 180);
        for (double d : dots(doc, {0, 1})) QVERIFY(d >= 0);
        // Only the gimbal finding, which no repair guesses at, is left.
        QCOMPARE(panel->findings().size(), std::size_t(1));
        QCOMPARE(panel->findings()[0].kind, std::string("gimbal"));
        QVERIFY(!panel->fixAllButton()->isEnabled());
        window.undo();
        QVERIFY(window.history().current() == original);
        QCOMPARE(window.history().size(), entries + 1);  // undo keeps the redo entry
        QCOMPARE(window.history().index(), entries - 1);
    }

    void aFindingWithoutAFixHasADisabledFixThatSaysWhy()
    {
        MainWindow window;
        QVERIFY(open(window, makeDoc({{gimbalTrack(1)}}), QStringLiteral("gimbal")));
        ProblemsPanel* panel = window.problemsPanel();
        const auto gimbal = findingsOf(*panel, "gimbal");
        QCOMPARE(gimbal.size(), std::size_t(1));
        QCOMPARE(panel->findings()[gimbal[0]].times, std::vector<double>{1.0});
        panel->selectFinding(gimbal[0]);
        QVERIFY(!panel->fixButton()->isEnabled());
        QVERIFY2(panel->fixButton()->toolTip().startsWith(QStringLiteral("No automatic fix")), qPrintable(panel->fixButton()->toolTip()));
        QTreeWidgetItem* row = panel->list()->topLevelItem(static_cast<int>(gimbal[0]));
        QCOMPARE(row->text(ProblemsPanel::kFix), QStringLiteral("none"));
        QCOMPARE(row->toolTip(ProblemsPanel::kFix), panel->fixButton()->toolTip());
        // The row's context menu: Fix disabled with the reason, Fix all, the Rotation menu.
        QStringList texts;
        bool fixEnabled = true;
        QString fixTip;
        QTimer::singleShot(0, [&] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu) return;
            for (QAction* a : menu->actions()) texts << a->text();
            fixEnabled = menu->actions().front()->isEnabled();
            fixTip = menu->actions().front()->toolTip();
            menu->close();
        });
        const QRect rect = panel->list()->visualItemRect(row);
        emit panel->list()->customContextMenuRequested(rect.center());
        QCOMPARE(texts, (QStringList{QStringLiteral("Fix (none)"), QStringLiteral("Fix all"), QString(), QStringLiteral("&Rotation")}));
        QVERIFY(!fixEnabled);
        QCOMPARE(fixTip, panel->fixButton()->toolTip());
        const std::size_t entries = window.history().size();
        QVERIFY(!panel->fix(gimbal[0]));
        QCOMPARE(window.history().size(), entries);
        QVERIFY(!panel->fixAllButton()->isEnabled());
    }

    void selectingAFindingSelectsItsClipTrackAndKeys()
    {
        MainWindow window;
        QVERIFY(open(window, makeDoc({{degreesTrack(2)}, {degreesTrack(2), flippedQuatTrack(1)}}), QStringLiteral("select")));
        QCOMPARE(window.currentClip(), 0);
        ProblemsPanel* panel = window.problemsPanel();
        std::size_t index = panel->findings().size();
        for (std::size_t i = 0; i < panel->findings().size(); ++i)
            if (panel->findings()[i].kind == "quaternion-sign-flip") index = i;
        QVERIFY(index < panel->findings().size());
        QCOMPARE(panel->findings()[index].track.clip, std::size_t(1));
        panel->selectFinding(index);

        QCOMPARE(window.currentClip(), 1);
        kinema::editor::CurveView* view = window.curveEditor()->view();
        QCOMPARE(view->clip(), window.history().current().clips[1]->id);
        QCOMPARE(window.curveEditor()->currentTrack(), 1);
        // The key at t = 2 in each of the quaternion's four component channels.
        const auto& items = view->selection().items();
        QCOMPARE(items.size(), std::size_t(4));
        for (const auto& id : items) {
            QCOMPARE(view->channels()[id.channel].ref.track, std::size_t(1));
            QCOMPARE(id.key, std::size_t(2));
        }
        // The Rotation menu acts on that track: to-euler on the quaternion, one undo step.
        QVERIFY(window.applyToTrack("to-euler", "XYZ", "Convert to Euler XYZ"));
        QVERIFY(window.history().current().clips[1]->tracks[1]->kind == TrackKind::EulerRotation);
        QCOMPARE(QString::fromStdString(window.history().undoLabel()), QStringLiteral("Convert to Euler XYZ"));
    }

    void rotationMenuConvertsTheChannelListsTrack()
    {
        MainWindow window;
        const Document original = makeDoc({{degreesTrack(2)}});
        QVERIFY(open(window, original, QStringLiteral("rotation")));
        // Nothing selected: the menu refuses and says so.
        QVERIFY(!window.applyToTrack("to-quaternion", "", "Convert to quaternion"));
        QVERIFY(window.history().current() == original);
        QTreeWidget* list = window.curveEditor()->channelList();
        list->setCurrentItem(list->topLevelItem(0)->child(0));  // the Euler track row
        QCOMPARE(window.curveEditor()->currentTrack(), 0);
        QAction* reinterpret = window.findChild<QAction*>(QStringLiteral("reinterpret-order-ZYX"));
        QVERIFY(reinterpret);
        reinterpret->trigger();
        QVERIFY(window.history().current().clips[0]->tracks[0]->order == EulerOrder::ZYX);
        QVERIFY(*window.history().current().clips[0]->tracks[0]->curves[0] == *original.clips[0]->tracks[0]->curves[0]);
        // The channel list's track label follows the order.
        QCOMPARE(list->topLevelItem(0)->child(0)->text(0), QStringLiteral("euler (ZYX)"));
        window.undo();
        QVERIFY(window.history().current() == original);
        // A quaternion operation on an Euler track is refused with the model's reason.
        list->setCurrentItem(list->topLevelItem(0)->child(0));
        QVERIFY(!window.applyToTrack("hemisphere", "", "Hemisphere"));
        QVERIFY(window.history().current() == original);
    }

    void diagnosesOnlyWhenTheDocumentChanged()
    {
        MainWindow window;
        QVERIFY(open(window, makeDoc({{degreesTrack(2)}, {flippedQuatTrack(1)}}), QStringLiteral("cheap")));
        ProblemsPanel* panel = window.problemsPanel();
        const std::size_t runs = panel->diagnoseRuns();
        QVERIFY(window.selectClip(QStringLiteral("clip1")));  // not an edit
        QCOMPARE(panel->diagnoseRuns(), runs);
        // An edit in the curve editor is diagnosed once.
        kinema::editor::CurveView* view = window.curveEditor()->view();
        QVERIFY(window.selectClip(QStringLiteral("clip0")));
        kinema::editor::Selection s;
        s.add({0, 1, kinema::editor::KeyPart::Key});
        view->setSelection(s);
        view->setInterpolation(Interpolation::Constant);
        QCOMPARE(panel->diagnoseRuns(), runs + 1);
        window.undo();
        QCOMPARE(panel->diagnoseRuns(), runs + 2);
    }

    void viewMenuTogglesTheDock()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QDockWidget* dock = window.problemsDock();
        QCOMPARE(dock->windowTitle(), QStringLiteral("Problems"));
        QVERIFY(dock->isVisible());
        QAction* toggle = dock->toggleViewAction();
        bool inViewMenu = false;
        for (QAction* a : window.menuBar()->actions())
            if (a->menu() && a->text() == QStringLiteral("&View")) inViewMenu = a->menu()->actions().contains(toggle);
        QVERIFY(inViewMenu);
        toggle->trigger();
        QVERIFY(!dock->isVisible());
    }
};

QTEST_MAIN(ProblemsPanelTest)
#include "problems_panel_test.moc"
