// The curve editor panel on the demo document: the channel list's filter, "selected node
// only" and toggles decide what the view shows, and numeric entry edits the selected key.
#include <QCheckBox>
#include <QLineEdit>
#include <QTreeWidget>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "io/kinema_file.h"
#include "model/edits.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
std::vector<QString> shownLabels(const CurveView& view)
{
    std::vector<QString> labels;
    const auto shown = shownChannels(view.channels());
    for (std::size_t i = 0; i < shown.size(); ++i)
        if (shown[i]) labels.push_back(view.channels()[i].label());
    return labels;
}

QTreeWidgetItem* findRow(QTreeWidget* list, const QString& text)
{
    const auto items = list->findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
    return items.isEmpty() ? nullptr : items.first();
}
}  // namespace

class CurveEditorTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    CurveEditor* editor = nullptr;

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(loadKinema(KINEMA_SOURCE_DIR "/resources/demo.kinema"));
        editor = new CurveEditor(*model);
        editor->resize(1200, 700);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor));
        model->setCurrentClip(model->document().clips[0]->id);  // "nod": lower_arm and upper_arm Euler, head quaternion
    }

    void cleanup()
    {
        delete editor;
        delete model;
    }

    void listsNodesTracksAndComponents()
    {
        QTreeWidget* list = editor->channelList();
        QCOMPARE(list->topLevelItemCount(), 3);
        QCOMPARE(list->topLevelItem(0)->text(0), QStringLiteral("lower_arm"));
        QCOMPARE(list->topLevelItem(2)->child(0)->childCount(), 4);  // quaternion x, y, z, w
        QCOMPARE(shownLabels(*editor->view()).size(), std::size_t(10));
    }

    void nameFilterHidesOtherChannels()
    {
        auto* filter = editor->findChild<QLineEdit*>(QStringLiteral("channelFilter"));
        QVERIFY(filter);
        QTest::keyClicks(filter, QStringLiteral("upper"));
        const auto labels = shownLabels(*editor->view());
        QCOMPARE(labels.size(), std::size_t(3));
        for (const QString& l : labels) QVERIFY(l.startsWith(QStringLiteral("upper_arm")));
    }

    void selectedNodeOnlyFollowsTheCurrentRow()
    {
        QTreeWidget* list = editor->channelList();
        auto* only = editor->findChild<QCheckBox*>(QStringLiteral("selectedNodeOnly"));
        QCOMPARE(only->text(), QStringLiteral("Selected node only"));
        list->setCurrentItem(list->topLevelItem(2)->child(0)->child(1));  // head rotation Y
        only->setChecked(true);
        auto labels = shownLabels(*editor->view());
        QCOMPARE(labels.size(), std::size_t(4));
        for (const QString& l : labels) QVERIFY(l.startsWith(QStringLiteral("head")));
        list->setCurrentItem(list->topLevelItem(0));
        labels = shownLabels(*editor->view());
        QCOMPARE(labels.size(), std::size_t(3));
        QVERIFY(labels[0].startsWith(QStringLiteral("lower_arm")));
    }

    void aNodeSelectedElsewhereIsTheListsNodeAndItsRowSelectsIt()
    {
        const Scene& scene = *model->document().scene;
        NodeId head = kNoNode, lowerArm = kNoNode;
        for (const Node& n : scene.nodes) {
            if (n.name == "head") head = n.id;
            if (n.name == "lower_arm") lowerArm = n.id;
        }
        QVERIFY(head != kNoNode && lowerArm != kNoNode);
        // Another panel (the Outliner) selects the head: the list follows, and the filter too.
        editor->findChild<QCheckBox*>(QStringLiteral("selectedNodeOnly"))->setChecked(true);
        model->setSelectedNodes({head});
        QCOMPARE(editor->channelList()->currentItem()->text(0), QStringLiteral("head"));
        for (const QString& l : shownLabels(*editor->view())) QVERIFY(l.startsWith(QStringLiteral("head")));
        // A row of the list selects its node for every panel.
        QTreeWidget* list = editor->channelList();
        list->setCurrentItem(list->topLevelItem(0)->child(0));  // lower_arm's euler row
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{lowerArm});
    }

    void visibilityAndSoloToggles()
    {
        QTreeWidget* list = editor->channelList();
        // Unchecking V on a track row hides its three curves.
        list->topLevelItem(0)->child(0)->setCheckState(1, Qt::Unchecked);
        QCOMPARE(shownLabels(*editor->view()).size(), std::size_t(7));
        // Solo on one component shows only it.
        list->topLevelItem(1)->child(0)->child(2)->setCheckState(3, Qt::Checked);
        const auto labels = shownLabels(*editor->view());
        QCOMPARE(labels.size(), std::size_t(1));
        QCOMPARE(labels[0], QStringLiteral("upper_arm · euler (XYZ) Z"));
        // Lock makes a channel read-only for the view's edits.
        list->topLevelItem(1)->child(0)->child(2)->setCheckState(2, Qt::Checked);
        QVERIFY(editor->view()->channels()[5].locked);
        QVERIFY(findRow(list, QStringLiteral("W")));
    }

    void numericEntryEditsTheSelectedKeyInDegrees()
    {
        Selection s;
        s.add({0, 1, KeyPart::Key});  // lower_arm X, key 1
        editor->view()->setSelection(s);
        auto* value = editor->findChild<QLineEdit*>(QStringLiteral("field1"));
        auto* time = editor->findChild<QLineEdit*>(QStringLiteral("field0"));
        QVERIFY(value && value->isEnabled());
        const Key before = curveAt(model->document(), {0, 0, 0}).keys[1];
        // Enter on a field the user did not change pushes nothing, though it shows 10 digits.
        QTest::keyClick(value, Qt::Key_Return);
        QCOMPARE(model->history().size(), std::size_t(1));
        // Shown in degrees, to 10 significant digits.
        QVERIFY(std::abs(value->text().toDouble() - before.value * 180 / std::numbers::pi) < 1e-8);
        value->selectAll();
        QTest::keyClicks(value, QStringLiteral("45"));
        QTest::keyClick(value, Qt::Key_Return);
        Key k = curveAt(model->document(), {0, 0, 0}).keys[1];
        QVERIFY(std::abs(k.value - std::numbers::pi / 4) < 1e-12);
        QCOMPARE(k.time, before.time);
        time->selectAll();
        QTest::keyClicks(time, QStringLiteral("0.625"));
        QTest::keyClick(time, Qt::Key_Return);
        k = curveAt(model->document(), {0, 0, 0}).keys[1];
        QCOMPARE(k.time, 0.625);
        QCOMPARE(model->history().size(), std::size_t(3));  // one entry per field
    }

    void showTrackMakesItCurrentFramesItAndSelectsTheKeysAtTimes()
    {
        // Track 2 of "nod" is head's quaternion: its keys, at the track's own scale.
        const auto& keys = model->document().clips[0]->tracks[2]->rotation->keys;
        QVERIFY(keys.size() >= 3);
        QVERIFY(editor->showTrack(2, {keys[1].time}));
        QCOMPARE(editor->currentTrack(), 2);
        const auto& items = editor->view()->selection().items();
        QCOMPARE(items.size(), std::size_t(4));  // x, y, z and w at that time
        for (const KeyId& id : items) {
            QCOMPARE(editor->view()->channels()[id.channel].ref.track, std::size_t(2));
            QCOMPARE(id.key, std::size_t(1));
        }
        // Every key of the track is inside the plot, and its components (within -1..1) fill
        // more than a tenth of the height: framed to the track, not to the Euler degrees.
        const ViewTransform& v = editor->view()->viewTransform();
        const QRectF plot = editor->view()->rect();
        double lo = 1e9, hi = -1e9;
        for (const QuatKey& k : keys)
            for (double c : {k.value.x, k.value.y, k.value.z, k.value.w}) {
                QVERIFY(plot.contains(v.toPixel(k.time, c)));
                lo = std::min(lo, v.y(c));
                hi = std::max(hi, v.y(c));
            }
        QVERIFY2(hi - lo > plot.height() / 10, qPrintable(QString::number(hi - lo)));
        QVERIFY(!editor->showTrack(3, {}));  // "nod" has three tracks
        QTreeWidget* list = editor->channelList();
        list->setCurrentItem(list->topLevelItem(0));  // a node row names no track
        QCOMPARE(editor->currentTrack(), -1);
        list->setCurrentItem(list->topLevelItem(0)->child(0)->child(1));  // a component row
        QCOMPARE(editor->currentTrack(), 0);
    }
};

QTEST_MAIN(CurveEditorTest)
#include "curve_editor_test.moc"
