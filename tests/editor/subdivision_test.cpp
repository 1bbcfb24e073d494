// Subdivision in the editor (docs/VIEWPORT.md, "Subdivision"), under xvfb-run with the xcb
// platform (the viewport needs GL): the Properties section marks the active node's mesh as
// a cage in one undo step; the viewport then draws it refined (Loop: 4^L times the cage's
// triangles) and skins the refined vertices on the GPU as the glTF spec's formula says
// with the refined joints and weights (computed here on the CPU); undo gives the cage
// back. With KINEMA_SCREENSHOT_DIR set it saves the refined figure there.
#include <QComboBox>
#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "editor/document_model.h"
#include "editor/subdivision_properties.h"
#include "editor/viewport.h"
#include "io/document_file.h"
#include "io/subdivision_mark.h"
#include "model/evaluate.h"
#include "reference_world.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

const char* kRig = KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb";

using kinema::reference::local;
using kinema::reference::world;

}  // namespace

class SubdivisionTest : public QObject {
    Q_OBJECT

private slots:
    void propertiesMarkTheMeshAndTheViewportDrawsItRefinedAndSkinned()
    {
        DocumentModel model;
        model.reset(openDocumentFile(kRig).doc);
        const Document cage = model.document();
        SubdivisionProperties props(model);
        Viewport view(model);
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));

        // The node with the mesh (rigged_figure: one skinned mesh).
        const std::vector<int> nodeMeshes = meshesOfNodes(*cage.source);
        int meshNode = -1;
        for (std::size_t n = 0; n < nodeMeshes.size(); ++n)
            if (nodeMeshes[n] == 0) meshNode = static_cast<int>(n);
        QVERIFY(meshNode >= 0);
        QVERIFY(!props.isEnabled());  // nothing selected
        model.setSelectedNodes({cage.scene->nodes[static_cast<std::size_t>(meshNode)].id});
        QVERIFY(props.isEnabled());
        QCOMPARE(props.levelBox()->currentIndex(), 0);
        const std::size_t cageTriangles = view.asset().meshes[0].primitives[0].indices.size() / 3;
        QCOMPARE(cageTriangles, std::size_t(256));

        // Level 2, Loop: one History entry, the mark in the source, 16 times the triangles.
        const std::size_t entries = model.history().size();
        props.levelBox()->setCurrentIndex(2);
        emit props.levelBox()->activated(2);
        QCOMPARE(model.history().size(), entries + 1);
        QCOMPARE(subdivisionMarks(*model.document().source).meshes[0], (SubdivisionMark{2, SubdivScheme::Loop}));
        QVERIFY(model.document().scene.sharesWith(cage.scene));  // nothing else changed
        const RenderPrimitive& refined = view.asset().meshes[0].primitives[0];
        QCOMPARE(refined.indices.size() / 3, cageTriangles * 16);

        // The GPU skins the refined vertices with the refined joints and weights as glTF 2.0
        // section 3.7.3.2 says: sum_i w_i * world(joint_i) * inverseBind_i, at a bent pose.
        const Document& doc = model.document();
        model.setCurrentClip(doc.clips[0]->id);
        const double t = doc.clips[0]->duration * 0.3;
        model.setTime(t);
        const Pose pose = sampleClip(*doc.scene, *doc.clips[0], t);
        const RenderSkin& skin = view.asset().skins[static_cast<std::size_t>(view.asset().nodeSkin[static_cast<std::size_t>(meshNode)])];
        std::vector<glm::dmat4> joint(skin.joints.size());
        for (std::size_t j = 0; j < skin.joints.size(); ++j) joint[j] = world(*doc.scene, pose, skin.joints[j]) * skin.inverseBind[j];
        const auto gpu = view.skinnedPositions(doc.scene->nodes[static_cast<std::size_t>(meshNode)].id);
        QCOMPARE(gpu.size(), std::size_t(1));
        QCOMPARE(gpu[0].size(), refined.vertexCount());
        double worst = 0, moved = 0;
        for (std::size_t v = 0; v < refined.vertexCount(); ++v) {
            glm::dmat4 m(0.0);
            double sum = 0;
            for (std::size_t i = 0; i < 4; ++i) {
                m += static_cast<double>(refined.weights[4 * v + i]) * joint[static_cast<std::size_t>(refined.joints[4 * v + i])];
                sum += refined.weights[4 * v + i];
            }
            QVERIFY(std::abs(sum - 1) < 1e-6);
            const glm::dvec3 bind(refined.positions[3 * v], refined.positions[3 * v + 1], refined.positions[3 * v + 2]);
            const glm::dvec3 want(m * glm::dvec4(bind, 1.0));
            worst = std::max(worst, glm::length(want - glm::dvec3(gpu[0][v])));
            moved = std::max(moved, glm::length(want - bind));
        }
        qInfo("%zu refined vertices, largest GPU - CPU distance %.3g m, largest move %.3g m", refined.vertexCount(), worst, moved);
        QVERIFY(moved > 0.05);
        QVERIFY(worst < 1e-4);

        if (const QString dir = qEnvironmentVariable("KINEMA_SCREENSHOT_DIR"); !dir.isEmpty()) {
            view.resize(800, 600);
            view.setShowGizmo(false);
            model.setSelectedNodes({});
            view.frameAll();
            view.grabFramebuffer().save(dir + QStringLiteral("/viewport-subdivision.png"));
            model.setSelectedNodes({doc.scene->nodes[static_cast<std::size_t>(meshNode)].id});
        }

        // Off: the mark goes, one more entry; undo twice gives the cage document back exactly.
        props.levelBox()->setCurrentIndex(0);
        emit props.levelBox()->activated(0);
        QCOMPARE(model.history().size(), entries + 2);
        QVERIFY(!subdivisionMarks(*model.document().source).meshes[0]);
        QCOMPARE(view.asset().meshes[0].primitives[0].indices.size() / 3, cageTriangles);
        model.undo();
        QCOMPARE(view.asset().meshes[0].primitives[0].indices.size() / 3, cageTriangles * 16);
        model.undo();
        QVERIFY(model.document() == cage);
    }
};

QTEST_MAIN(SubdivisionTest)
#include "subdivision_test.moc"
