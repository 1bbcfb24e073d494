// End to end, as a user works: open a Blender-style .glb from ../shared/assets, retime one
// key in the dope sheet with the mouse, export through the Export dialog, and let three.js
// (GLTFLoader, in Node, tests/conformance/clip_tracks.mjs) say what it plays: that key moved
// to the frame it was dropped on, every other number exactly as three.js read the original.
#include <QApplication>
#include <QDialogButtonBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/dope_sheet.h"
#include "editor/export_dialog.h"
#include "editor/main_window.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
const QString kBox = QStringLiteral(KINEMA_SHARED_DIR "/assets/khronos-samples/BoxAnimated.glb");

// three.js's tracks of a glTF file, or an empty object (and a failed check) if Node fails.
QJsonObject threeTracks(const QString& file)
{
    QProcess node;
    node.setWorkingDirectory(QStringLiteral(KINEMA_CONFORMANCE_DIR));
    node.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    node.start(QStringLiteral(KINEMA_NODE), {QStringLiteral("clip_tracks.mjs"), file});
    if (!node.waitForFinished(300000) || node.exitCode() != 0) return {};
    return QJsonDocument::fromJson(node.readAllStandardOutput()).object();
}

QJsonObject trackOf(const QJsonObject& tracks, int node, const QString& property)
{
    for (const QJsonValue& t : tracks[QStringLiteral("clips")].toArray()[0].toObject()[QStringLiteral("tracks")].toArray())
        if (t[QStringLiteral("node")].toInt() == node && t[QStringLiteral("property")].toString() == property) return t.toObject();
    return {};
}
}  // namespace

class EndToEndTest : public QObject {
    Q_OBJECT
private slots:
    void retimeInTheDopeSheetThenExportPlaysInThreeJsWithExactlyThatKeyMoved()
    {
        QTemporaryDir dir;
        MainWindow window(nullptr, dir.filePath(QStringLiteral("recovery")));
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(kBox));
        const Document& doc = window.model().document();
        // BoxAnimated: node 0's translation has keys at 0, 1.25, 2.5 and 3.708 s (LINEAR).
        const Clip& clip = *doc.clips[0];
        int translation = -1;
        for (std::size_t t = 0; t < clip.tracks.size(); ++t)
            if (clip.tracks[t]->kind == TrackKind::Translation) translation = static_cast<int>(t);
        QVERIFY(translation >= 0);
        const TrackId id = clip.tracks[static_cast<std::size_t>(translation)]->id;
        QCOMPARE(clip.tracks[static_cast<std::size_t>(translation)]->curves[0]->keys[1].time, 1.25);

        DopeSheet* sheet = window.dopeSheet();
        sheet->parentWidget()->show();
        sheet->parentWidget()->raise();
        QTRY_VERIFY(sheet->isVisible() && sheet->width() > 300);
        const int row = sheet->rowOfTrack(id);
        QVERIFY(row >= 0);
        // Drop 10.2 frames later (30 fps): the key snaps to frame round(37.5 + 10.2) = 48, 1.6 s.
        const QPoint from(static_cast<int>(std::lround(sheet->xOfTime(1.25))), static_cast<int>(std::lround(sheet->yOfRow(static_cast<std::size_t>(row)))));
        const QPoint to(static_cast<int>(std::lround(sheet->xOfTime(1.25 + 10.2 / 30))), from.y());
        QTest::mousePress(sheet, Qt::LeftButton, Qt::NoModifier, from);
        for (int i = 1; i <= 5; ++i) QTest::mouseMove(sheet, from + (to - from) * i / 5);
        QTest::mouseRelease(sheet, Qt::LeftButton, Qt::NoModifier, to);
        const Track& moved = *window.model().document().clips[0]->tracks[static_cast<std::size_t>(translation)];
        for (const auto& curve : moved.curves) QCOMPARE(curve->keys[1].time, 48.0 / 30);
        QCOMPARE(window.model().history().size(), std::size_t(2));  // one undo step
        QCOMPARE(QString::fromStdString(window.model().history().undoLabel()), QStringLiteral("Retime keys"));

        const QString out = dir.filePath(QStringLiteral("box_retimed.glb"));
        bool filled = false;
        QTimer answer;
        connect(&answer, &QTimer::timeout, [&] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<ExportDialog*>(w); d && d->isVisible() && !filled) {
                    filled = true;
                    d->outputField()->setText(out);  // the defaults: glb, exact cubic
                    QTest::mouseClick(d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
                }
        });
        answer.start(10);
        window.exportDocument();
        QVERIFY(filled);

        const QJsonObject before = threeTracks(kBox);
        const QJsonObject after = threeTracks(out);
        QVERIFY2(!before.isEmpty() && !after.isEmpty(), "node clip_tracks.mjs failed (see stderr)");
        // The rotation (node 2) is untouched: same times, and each key the same rotation. The
        // export may write a LINEAR key as -q for hemisphere continuity (docs/EXPORT.md), which
        // three.js's slerpFlat plays identically, so each key equals q or -q exactly.
        const QJsonObject qa = trackOf(after, 2, QStringLiteral("quaternion"));
        const QJsonObject qb = trackOf(before, 2, QStringLiteral("quaternion"));
        QCOMPARE(qa[QStringLiteral("times")], qb[QStringLiteral("times")]);
        QCOMPARE(qa[QStringLiteral("interpolation")], qb[QStringLiteral("interpolation")]);
        const QJsonArray va = qa[QStringLiteral("values")].toArray(), vb = qb[QStringLiteral("values")].toArray();
        QCOMPARE(va.size(), vb.size());
        for (qsizetype k = 0; k + 3 < va.size(); k += 4) {
            bool same = true, negated = true;
            for (qsizetype c = k; c < k + 4; ++c) {
                same &= va[c].toDouble() == vb[c].toDouble();
                negated &= va[c].toDouble() == -vb[c].toDouble();
            }
            QVERIFY2(same || negated, qPrintable(QStringLiteral("rotation key %1 changed").arg(k / 4)));
        }
        const QJsonObject a = trackOf(after, 0, QStringLiteral("position"));
        const QJsonObject b = trackOf(before, 0, QStringLiteral("position"));
        QVERIFY(!a.isEmpty() && !b.isEmpty());
        QCOMPARE(a[QStringLiteral("interpolation")], b[QStringLiteral("interpolation")]);  // still LINEAR
        QCOMPARE(a[QStringLiteral("values")], b[QStringLiteral("values")]);
        QJsonArray times = b[QStringLiteral("times")].toArray();
        QCOMPARE(times[1].toDouble(), 1.25);
        times[1] = static_cast<double>(static_cast<float>(48.0 / 30));  // a float32 time in the file
        QCOMPARE(a[QStringLiteral("times")].toArray(), times);
    }
};

QTEST_MAIN(EndToEndTest)
#include "end_to_end_test.moc"
