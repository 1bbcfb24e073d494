// The Export dialog shows what diagnose calls an error in the clips chosen, with its repair,
// before anything is exported; only for the clips that are checked.
#include <QLabel>
#include <QComboBox>
#include <QListWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "editor/export_dialog.h"
#include "io/document_file.h"
#include "io/render_asset.h"
#include "tests/model/repair_docs.h"

using namespace kinema;
using namespace kinema::editor;

class ExportDialogTest : public QObject {
    Q_OBJECT

private slots:
    void showsTheFindingsOfTheChosenClipsWithTheirRepair()
    {
        // Clip "swing": CUBICSPLINE keys 90 degrees apart about Z with the second stored
        // negated (a sign flip); clip "calm": the same without the flip.
        using namespace kinema::test;
        Document doc = docWith({quatTrack(Interpolation::Cubic, {qkey(0, aboutZ(0)), qkey(1, -aboutZ(kPi / 2))})});
        doc.clips[0].edit().name = "swing";
        Clip calm;
        calm.name = "calm";
        calm.tracks.push_back(quatTrack(Interpolation::Cubic, {qkey(0, aboutZ(0)), qkey(1, aboutZ(kPi / 2))}));
        calm.duration = 1;
        doc.clips.push_back(std::move(calm));

        ExportDialog dialog(doc, QStringLiteral("/tmp/x.glb"));
        const QString text = dialog.findingsLabel()->text();
        QVERIFY2(text.contains(QStringLiteral("clip \"swing\", node 0 \"thing1\", track 0 (rotation): quaternion-sign-flip at key 1 (1 s)")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("fix --only hemisphere")), qPrintable(text));
        QVERIFY(!text.contains(QStringLiteral("\"calm\"")));
        QVERIFY(!dialog.findingsLabel()->isHidden());

        dialog.clipList()->item(0)->setCheckState(Qt::Unchecked);  // only "calm": nothing to say
        QVERIFY(dialog.findingsLabel()->text().isEmpty());
        QVERIFY(dialog.findingsLabel()->isHidden());
    }

    // Subdivide: the choice reaches the request (glTF only) and the export job writes the
    // refined mesh (Loop: 4 triangles per cage triangle per level).
    void subdivideOptionWritesTheRefinedMesh()
    {
        const Document doc = openDocumentFile(KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb").doc;
        QTemporaryDir dir;
        ExportDialog dialog(doc, dir.filePath(QStringLiteral("rig.glb")));
        QCOMPARE(dialog.subdivideBox()->count(), 7);
        dialog.subdivideBox()->setCurrentIndex(5);  // every mesh at level 2
        ExportRequest r = dialog.request();
        QCOMPARE(r.subdivideLevel, 2);
        QVERIFY(r.subdivideAll);
        dialog.subdivideBox()->setCurrentIndex(1);  // cages at level 1
        QCOMPARE(dialog.request().subdivideLevel, 1);
        QVERIFY(!dialog.request().subdivideAll);
        dialog.formatBox()->setCurrentIndex(2);  // three.js clip JSON: clips only
        QVERIFY(!dialog.subdivideBox()->isEnabled());
        QCOMPARE(dialog.request().subdivideLevel, 0);

        r.format = ExportFormat::Glb;
        r.subdivideLevel = 1;
        r.subdivideAll = true;
        r.output = dir.filePath(QStringLiteral("rig.glb"));
        const std::atomic<bool> cancelled{false};
        runExport(doc, r, cancelled);
        const Document out = openDocumentFile(r.output.toStdString()).doc;
        const RenderAsset cage = renderAsset(*doc.source, *doc.scene), refined = renderAsset(*out.source, *out.scene);
        QCOMPARE(refined.meshes[0].primitives[0].indices.size(), 4 * cage.meshes[0].primitives[0].indices.size());
        QCOMPARE(refined.skins.size(), cage.skins.size());
    }
};

QTEST_MAIN(ExportDialogTest)
#include "export_dialog_test.moc"
