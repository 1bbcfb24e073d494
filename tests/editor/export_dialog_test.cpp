// The Export dialog shows what diagnose calls an error in the clips chosen, with its repair,
// before anything is exported; only for the clips that are checked.
#include <QLabel>
#include <QListWidget>
#include <QtTest>

#include "editor/export_dialog.h"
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
};

QTEST_MAIN(ExportDialogTest)
#include "export_dialog_test.moc"
