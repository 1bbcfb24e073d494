// Bake graph to clip, from the Graph Editor's key (Ctrl+B), on the demo's lamp_performance
// graph (a warped timed crossfade, an additive layer and a mask: three.js cannot play it
// from a recipe). The new clip is one undo step and becomes the current clip; exported as
// glTF and played by three.js (GLTFLoader + AnimationMixer in Node,
// tests/conformance/sample_gltf.mjs), it matches Kinema's evaluation of the graph within
// the deviation the bake reported plus the export's own.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/graph_view.h"
#include "graph/evaluate_graph.h"
#include "io/gltf_export.h"
#include "model/edits.h"
#include "tests/editor/demo_document.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
QJsonObject threeSamples(const QString& file, const QString& clip, const QString& times)
{
    QProcess node;
    node.setWorkingDirectory(QStringLiteral(KINEMA_CONFORMANCE_DIR));
    node.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    node.start(QStringLiteral(KINEMA_NODE), {QStringLiteral("sample_gltf.mjs"), file, QStringLiteral("--times"), times,
                                             QStringLiteral("--clip"), clip});
    if (!node.waitForFinished(300000) || node.exitCode() != 0) return {};
    return QJsonDocument::fromJson(node.readAllStandardOutput()).object();
}

double angleDegrees(const Quat& a, const QJsonArray& b)
{
    const double d = std::abs(a.x * b[0].toDouble() + a.y * b[1].toDouble() + a.z * b[2].toDouble() + a.w * b[3].toDouble());
    return 2 * std::acos(std::min(1.0, d)) * 180 / 3.14159265358979323846;
}
}  // namespace

class GraphEditorBakeTest : public QObject {
    Q_OBJECT
private slots:
    void aBakeMadeInTheEditorPlaysInThreeJsAsTheGraphWithinItsDeviation()
    {
        DocumentModel model;
        model.reset(test::demoDocument());
        const Document original = model.document();
        const int gi = original.graphIndex("lamp_performance");
        QVERIFY(gi >= 0);
        model.setCurrentGraph(original.graphs[static_cast<std::size_t>(gi)]->id);
        GraphView view(model);
        view.resize(900, 500);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));

        QTest::keyClick(&view, Qt::Key_B, Qt::ControlModifier);
        const GraphBakeOutcome& bake = view.lastBake();
        QVERIFY2(bake.baked, qPrintable(bake.report));
        QCOMPARE(bake.clip, std::string("lamp_performance baked"));
        QCOMPARE(model.history().size(), std::size_t(2));
        QCOMPARE(model.history().label(1), std::string("Bake graph to clip"));
        const Document& doc = model.document();
        QCOMPARE(doc.clips.size(), original.clips.size() + 1);
        const int ci = doc.clipIndex(bake.clip);
        QVERIFY(ci >= 0);
        QCOMPARE(model.currentGraph(), original.graphs[static_cast<std::size_t>(gi)]->id);  // still the one shown
        QCOMPARE(doc.graphs, original.graphs);  // the graph itself is left alone

        // Export only the baked clip, let three.js play it, compare with the graph.
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("baked.glb"));
        GltfExportOptions options;
        options.clip = bake.clip;
        const GltfExportReport exported = exportGltf(doc, file.toStdString(), options);
        const GraphEvaluator graph(original, *original.graphs[static_cast<std::size_t>(gi)]);
        QStringList times;
        std::vector<double> ts;
        for (double t = 0.003; t < graph.naturalDuration(); t += 0.01) {
            ts.push_back(t);
            times << QString::number(t, 'g', 17);
        }
        const QJsonObject three = threeSamples(file, QString::fromStdString(bake.clip), times.join(QLatin1Char(',')));
        QVERIFY2(!three.isEmpty(), "node sample_gltf.mjs failed (see stderr)");
        const QJsonArray clips = three[QStringLiteral("clips")].toArray();
        QCOMPARE(clips.size(), 1);
        const double units = bake.maxDeviation + exported.maxDeviation(false) + 1e-5;      // float32 files
        const double degrees = bake.maxDeviationDegrees + exported.maxDeviation(true) + 2e-3;
        double worstUnits = 0, worstDegrees = 0;
        std::size_t compared = 0;
        const QJsonArray nodes = clips[0].toObject()[QStringLiteral("nodes")].toArray();
        QVERIFY(!nodes.isEmpty());
        for (std::size_t k = 0; k < ts.size(); ++k) {
            const Pose pose = graph.evaluate(ts[k]);
            for (const QJsonValue& n : nodes) {
                const auto index = static_cast<std::size_t>(n[QStringLiteral("index")].toInt());  // glTF node i = scene node i
                const NodePose& p = pose.nodes[index];
                const QJsonArray t = n[QStringLiteral("translation")].toArray()[static_cast<qsizetype>(k)].toArray();
                const QJsonArray s = n[QStringLiteral("scale")].toArray()[static_cast<qsizetype>(k)].toArray();
                for (int c = 0; c < 3; ++c) {
                    worstUnits = std::max(worstUnits, std::abs(p.translation[c] - t[c].toDouble()));
                    worstUnits = std::max(worstUnits, std::abs(p.scale[c] - s[c].toDouble()));
                }
                worstDegrees = std::max(worstDegrees, angleDegrees(p.rotation, n[QStringLiteral("rotation")].toArray()[static_cast<qsizetype>(k)].toArray()));
                ++compared;
            }
        }
        qInfo("compared %zu node samples: three.js vs graph %.3g units, %.3g deg; bake reported %.3g units, %.3g deg", compared,
              worstUnits, worstDegrees, bake.maxDeviation, bake.maxDeviationDegrees);
        QVERIFY2(worstUnits <= units, qPrintable(QStringLiteral("%1 > %2 units").arg(worstUnits).arg(units)));
        QVERIFY2(worstDegrees <= degrees, qPrintable(QStringLiteral("%1 > %2 deg").arg(worstDegrees).arg(degrees)));

        QVERIFY(model.undo());
        QCOMPARE(model.document(), original);
    }
};

QTEST_MAIN(GraphEditorBakeTest)
#include "graph_editor_bake_test.moc"
