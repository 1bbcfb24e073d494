// Animation > Reduce Keys on a document model: the selected node's tracks only, the
// dialog's tolerances reach the reduction, one undo step that restores the document
// exactly. The motion's deviation is measured with model/evaluate.h against a shape known
// in closed form (a sine baked at 60 fps).
#include <QDoubleSpinBox>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/reduce_dialog.h"
#include "model/evaluate.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Track bakedSine(NodeId node, TrackKind kind)
{
    Track t = makeTrack(node, kind);
    for (std::size_t c = 0; c < 3; ++c) {
        Curve curve;
        for (int i = 0; i <= 240; ++i) {
            Key k;
            k.time = i / 60.0;
            k.value = std::sin(k.time * (1.0 + static_cast<double>(c)));
            k.interpolation = Interpolation::Linear;
            curve.keys.push_back(k);
        }
        t.curves[c] = std::move(curve);
    }
    return t;
}

Document twoNodes()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "arm", kNoNode, {}, {}, {1, 1, 1}, {}});
    scene.nodes.push_back({2, "leg", kNoNode, {}, {}, {1, 1, 1}, {}});
    doc.scene = scene;
    Clip clip;
    clip.name = "take";
    clip.duration = 4;
    clip.tracks.emplace_back(bakedSine(1, TrackKind::Translation));
    clip.tracks.emplace_back(bakedSine(2, TrackKind::Translation));
    doc.clips.emplace_back(clip);
    assignMissingIds(doc);
    return doc;
}

}  // namespace

class ReduceDialogTest : public QObject {
    Q_OBJECT
private slots:
    void reducesTheSelectedNodesTracksInOneUndoStep()
    {
        DocumentModel model;
        const Document original = twoNodes();
        model.reset(original);
        model.setCurrentClip(original.clips[0]->id);
        model.setSelectedNodes({1});
        const std::vector<TrackId> targets = reduceTargets(model);
        QCOMPARE(targets.size(), std::size_t{1});
        QCOMPARE(targets[0], original.clips[0]->tracks[0]->id);

        ReduceDialog dialog(model);
        auto* position = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("positionTolerance"));
        QVERIFY(position);
        position->setValue(1e-3);
        QCOMPARE(dialog.options().positionTolerance, 1e-3);

        const std::size_t entries = model.history().size();
        const auto report = reduceKeys(model, dialog.options(), targets, nullptr);
        QVERIFY(report);
        QCOMPARE(model.history().size(), entries + 1);
        QCOMPARE(QString::fromStdString(model.history().undoLabel()), QStringLiteral("Reduce keys"));
        const Clip& clip = *model.document().clips[0];
        QVERIFY(clip.tracks[0]->curves[0]->keys.size() < 40);                // reduced
        QCOMPARE(clip.tracks[1]->curves[0]->keys.size(), std::size_t{241});  // not selected
        // The reduced arm stays within 1e-3 of the baked sine, 16 points per frame.
        double worst = 0;
        for (int i = 0; i < 240 * 16; ++i) {
            const double t = i / (60.0 * 16);
            const auto a = sampleClip(*original.scene, *original.clips[0], t).nodes[0].translation;
            const auto b = sampleClip(*model.document().scene, clip, t).nodes[0].translation;
            worst = std::max(worst, std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)));
        }
        QVERIFY2(worst <= 1.05e-3, qPrintable(QString::number(worst)));
        QVERIFY(reduceSummary(*report).contains(QStringLiteral("of 1 tracks")));

        QVERIFY(model.undo());
        QVERIFY(model.document() == original);
    }

    void nothingToReduceIsNoStep()
    {
        DocumentModel model;
        Document doc = twoNodes();
        model.reset(doc);
        model.setCurrentClip(doc.clips[0]->id);
        const std::size_t entries = model.history().size();
        ReduceOptions tight;
        tight.positionTolerance = 1e-12;  // tighter than the bake's own corners
        const auto report = reduceKeys(model, tight, reduceTargets(model), nullptr);
        QVERIFY(report);
        QCOMPARE(model.history().size(), entries);
        QVERIFY(reduceSummary(*report).startsWith(QStringLiteral("Nothing to reduce")));
    }
};

QTEST_MAIN(ReduceDialogTest)
#include "reduce_dialog_test.moc"
