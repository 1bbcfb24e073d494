// The 3D viewport under xvfb-run with the xcb platform and Mesa's llvmpipe (QOpenGLWidget
// crashes offscreen). What it draws is checked against sources of its own: the pose from
// the model's evaluation, world matrices and the camera's projection built here with GLM
// (glm::translate * mat4_cast * scale, glm::lookAt, glm::perspective), and for skinning the
// glTF spec's formula (section 3.7.3.2) on the file's own accessors read with tinygltf.
#include <QAction>
#include <QDockWidget>
#include <QMenuBar>
#include <QBuffer>
#include <QTemporaryDir>
#include <QImage>
#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>

#include "demo_document.h"
#include "editor/document_model.h"
#include "editor/keying.h"
#include "editor/main_window.h"
#include "editor/viewport.h"
#include "editor/viewport_lines.h"
#include "io/document_file.h"
#include "graph/evaluate_graph.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "reference_world.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

const char* kRig = KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb";

using kinema::reference::local;
using kinema::reference::world;

// The pixel a world point lands on in a w x h viewport with the camera's parameters.
glm::dvec2 projected(const OrbitCamera& c, int w, int h, const glm::dvec3& p)
{
    const glm::dmat4 vp = glm::perspective(c.fovY, double(w) / h, c.nearPlane(), c.farPlane()) * glm::lookAt(c.eye(), c.target, c.up());
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    return {(clip.x / clip.w * 0.5 + 0.5) * w, (0.5 - clip.y / clip.w * 0.5) * h};
}

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b)
{
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + ab * t));
}

std::vector<double> accessorFloats(const tinygltf::Model& m, int index, int comps)
{
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const unsigned char* base = m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const std::size_t stride = v.byteStride ? v.byteStride : static_cast<std::size_t>(size * comps);
    std::vector<double> out;
    for (std::size_t e = 0; e < a.count; ++e)
        for (int c = 0; c < comps; ++c) {
            const unsigned char* p = base + e * stride + static_cast<std::size_t>(c * size);
            if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
                float f;
                std::memcpy(&f, p, 4);
                out.push_back(f);
            } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
                out.push_back(a.normalized ? *p / 255.0 : *p);
            } else {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                out.push_back(a.normalized ? u / 65535.0 : u);
            }
        }
    return out;
}

}  // namespace

class ViewportTest : public QObject {
    Q_OBJECT

    std::unique_ptr<DocumentModel> model;
    std::unique_ptr<Viewport> view;

    void open(Document doc)
    {
        model = std::make_unique<DocumentModel>();
        model->reset(std::move(doc));
        view = std::make_unique<Viewport>(*model);
        view->resize(640, 480);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
    }

private slots:
    void cleanup()
    {
        view.reset();
        model.reset();
    }

    // (a) The demo's head, selected, at two times: its axes' pixels are where its
    // evaluated transform projects, and they moved between the times.
    void animatedNodeMovesWhereItProjects()
    {
        open(test::demoDocument());
        view->setShowGrid(false);
        view->setShowGizmo(false);  // its X arrow lies along the head's X axis
        view->setShowPaths(false);  // the head's path starts at its origin
        const Document& doc = model->document();
        const std::size_t clip = static_cast<std::size_t>(doc.clipIndex("nod"));
        model->setCurrentClip(doc.clips[clip]->id);
        const int head = 3;
        QCOMPARE(QString::fromStdString(doc.scene->nodes[head].name), QStringLiteral("head"));
        model->setSelectedNodes({doc.scene->nodes[head].id});
        view->frameAll();
        glm::dvec2 centres[2];
        const double times[2] = {0.0, 0.5};
        for (int k = 0; k < 2; ++k) {
            model->setTime(times[k]);
            const QImage image = view->grabFramebuffer();
            if (qEnvironmentVariableIsSet("KINEMA_VIEWPORT_DUMP")) image.save(QStringLiteral("/tmp/vp_%1.png").arg(k));
            const glm::dmat4 m = world(*doc.scene, sampleClip(*doc.scene, *doc.clips[clip], times[k]), head);
            const glm::dvec3 origin(m[3]);
            const glm::dvec2 o = projected(view->camera(), image.width(), image.height(), origin);
            glm::dvec2 tips[3];
            for (int a = 0; a < 3; ++a)
                tips[a] = projected(view->camera(), image.width(), image.height(), origin + glm::normalize(glm::dvec3(m[a])) * view->axisLength());
            // Every pixel of the selected colour lies on one of the three projected axes, and
            // the projected origin and each tip have one near them. (Ends can be hidden where
            // another line runs alongside: 4x multisampling mixes their colours there.)
            const QColor want = QColor::fromRgbF(kSelectedColour.r, kSelectedColour.g, kSelectedColour.b);
            int count = 0;
            double worst = 0, nearOrigin = 1e9, nearTip[3] = {1e9, 1e9, 1e9};
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    if (std::abs(c.red() - want.red()) > 6 || std::abs(c.green() - want.green()) > 6 || std::abs(c.blue() - want.blue()) > 6)
                        continue;
                    const glm::dvec2 p(x + 0.5, y + 0.5);
                    double d = 1e9;
                    for (int a = 0; a < 3; ++a) {
                        d = std::min(d, segmentDistance(p, o, tips[a]));
                        nearTip[a] = std::min(nearTip[a], glm::length(p - tips[a]));
                    }
                    worst = std::max(worst, d);
                    nearOrigin = std::min(nearOrigin, glm::length(p - o));
                    ++count;
                }
            qInfo("t=%.2f: %d pixels, farthest %.2f px from the projected axes; origin %.2f px, tips %.2f %.2f %.2f px from one", times[k], count,
                  worst, nearOrigin, nearTip[0], nearTip[1], nearTip[2]);
            QVERIFY2(count > 10, "no pixels in the selected colour");
            QVERIFY(worst < 1.5);
            QVERIFY(nearOrigin < 2.5);
            for (double d : nearTip) QVERIFY(d < 12);
            centres[k] = o;
        }
        QVERIFY2(glm::length(centres[1] - centres[0]) > 10, "the head did not move on screen");
    }

    // The head's motion path: its world position at every frame of the clip.
    void motionPathFollowsTheClip()
    {
        open(test::demoDocument());
        const Document& doc = model->document();
        const std::size_t clip = static_cast<std::size_t>(doc.clipIndex("nod"));
        model->setCurrentClip(doc.clips[clip]->id);
        const int head = 3;
        model->setSelectedNodes({doc.scene->nodes[head].id});
        const auto& paths = view->motionPaths();
        QCOMPARE(paths.size(), std::size_t(1));
        const Clip& c = *doc.clips[clip];
        const auto frames = static_cast<std::size_t>(std::floor(c.duration * c.fps + 1e-9)) + 1;  // 0 .. duration
        QCOMPARE(paths[0].points.size(), frames);
        double worst = 0;
        for (std::size_t k = 0; k < frames; ++k) {
            const glm::dvec3 want(world(*doc.scene, sampleClip(*doc.scene, c, static_cast<double>(k) / c.fps), head)[3]);
            worst = std::max(worst, glm::length(want - paths[0].points[k]));
        }
        QVERIFY(worst < 1e-9);
    }

    // The base colour texture, with glTF's UV origin at the image's top-left: a quad in
    // z = 0 whose vertex (x, y) has uv (x, 1 - y), textured with an 8x8 image of four
    // quadrants (top-left red, top-right green, bottom-left blue, bottom-right white), shows
    // each quadrant's colour at the matching quarter of the quad.
    void baseColourTexture()
    {
        QImage texture(8, 8, QImage::Format_RGB32);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                texture.setPixelColor(x, y, y < 4 ? (x < 4 ? Qt::red : Qt::green) : (x < 4 ? Qt::blue : Qt::white));
        QByteArray png;
        QBuffer io(&png);
        io.open(QIODevice::WriteOnly);
        texture.save(&io, "PNG");
        QByteArray bin;
        const auto put = [&bin](auto v) { bin.append(reinterpret_cast<const char*>(&v), sizeof v); };
        for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put(f);   // 0..47
        for (float f : {0.f, 1.f, 1.f, 1.f, 1.f, 0.f, 0.f, 0.f}) put(f);                       // 48..79
        for (int i : {0, 1, 2, 0, 2, 3}) put(static_cast<std::uint16_t>(i));                                   // 80..91
        const QString json = QStringLiteral(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],"textures":[{"source":0}],
"images":[{"uri":"data:image/png;base64,%1"}],"buffers":[{"byteLength":92,"uri":"data:application/octet-stream;base64,%2"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":32},{"buffer":0,"byteOffset":80,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"},{"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}]})")
                                 .arg(QString::fromLatin1(png.toBase64()), QString::fromLatin1(bin.toBase64()));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("quad.gltf"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(json.toUtf8());
        file.close();
        open(openDocumentFile(path.toStdString()).doc);
        view->setShowGrid(false);
        view->camera().yaw = 0.3;
        view->camera().pitch = 0.2;
        view->frameAll();
        const QImage image = view->grabFramebuffer();
        struct Probe {
            double x, y;
            const char* what;
            bool (*ok)(const QColor&);
        };
        const Probe probes[] = {
            {0.25, 0.75, "red", [](const QColor& c) { return c.red() > 100 && c.green() < c.red() / 3 && c.blue() < c.red() / 3; }},
            {0.75, 0.75, "green", [](const QColor& c) { return c.green() > 100 && c.red() < c.green() / 3 && c.blue() < c.green() / 3; }},
            {0.25, 0.25, "blue", [](const QColor& c) { return c.blue() > 100 && c.red() < c.blue() / 3 && c.green() < c.blue() / 3; }},
            {0.75, 0.25, "white", [](const QColor& c) { return c.red() > 100 && std::abs(c.red() - c.green()) < 30 && std::abs(c.red() - c.blue()) < 30; }},
        };
        for (const Probe& p : probes) {
            const glm::dvec2 px = projected(view->camera(), image.width(), image.height(), {p.x, p.y, 0.0});
            const QColor c = image.pixelColor(int(px.x), int(px.y));
            qInfo("quad (%.2f, %.2f) at pixel (%.0f, %.0f): %s, want %s", p.x, p.y, px.x, px.y, qPrintable(c.name()), p.what);
            QVERIFY(p.ok(c));
        }
    }

    // A rotate gizmo drag on the world X ring with Auto-key on keys the head's quaternion
    // track at the playhead in one step, and the head's world rotation changes by a turn
    // about world X only: new * old^-1 has no Y or Z axis component.
    void rotateDragTurnsAboutTheRingsAxis()
    {
        open(test::demoDocument());
        QAction autoKey;
        autoKey.setCheckable(true);
        autoKey.setChecked(true);
        view->setAutoKeyAction(&autoKey);
        const Document before = model->document();
        const std::size_t clip = static_cast<std::size_t>(before.clipIndex("nod"));
        model->setCurrentClip(before.clips[clip]->id);
        const int head = 3;
        model->setSelectedNodes({before.scene->nodes[head].id});
        model->setTime(0.3);
        view->frameAll();
        view->setGizmoMode(GizmoMode::Rotate);
        const auto handle = view->gizmoHandle(0);
        QVERIFY(handle.has_value());
        const glm::dvec3 origin(world(*before.scene, sampleClip(*before.scene, *before.clips[clip], 0.3), head)[3]);
        const glm::dvec2 centre = projected(view->camera(), view->width(), view->height(), origin);
        const glm::dvec2 radial = glm::normalize(glm::dvec2(handle->x(), handle->y()) - centre);
        const QPoint from = handle->toPoint();
        const QPoint to = from + QPoint(int(std::lround(-radial.y * 30)), int(std::lround(radial.x * 30)));
        const std::size_t entries = model->history().size();
        QTest::mousePress(view.get(), Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(to), view->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view.get(), &move);
        QTest::mouseRelease(view.get(), Qt::LeftButton, {}, to);
        QCOMPARE(model->history().size(), entries + 1);
        const Document& after = model->document();
        const glm::dmat4 was = world(*before.scene, sampleClip(*before.scene, *before.clips[clip], 0.3), head);
        const glm::dmat4 now = world(*after.scene, sampleClip(*after.scene, *after.clips[clip], 0.3), head);
        const glm::dquat turn = glm::quat_cast(glm::dmat3(now)) * glm::inverse(glm::quat_cast(glm::dmat3(was)));
        qInfo("turn (x %.6f, y %.6f, z %.6f, w %.6f)", turn.x, turn.y, turn.z, turn.w);
        QVERIFY(std::abs(turn.x) > 0.01);
        QVERIFY(std::abs(turn.y) < 1e-6 && std::abs(turn.z) < 1e-6);
        QVERIFY(glm::length(glm::dvec3(now[3]) - glm::dvec3(was[3])) < 1e-9);  // turned about its origin
    }

    // The main window docks the viewport as "viewportDock" (kinema --raise viewportDock),
    // toggled from the View menu, with Animation > Auto-key driving its gizmo.
    void dockedInTheMainWindow()
    {
        QTemporaryDir recovery;
        MainWindow window(nullptr, recovery.path());
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("viewportDock"));
        QVERIFY(dock);
        QVERIFY(window.viewport());
        QCOMPARE(dock->widget(), static_cast<QWidget*>(window.viewport()));
        bool inViewMenu = false;
        for (QAction* menu : window.menuBar()->actions())
            if (menu->menu())
                for (QAction* a : menu->menu()->actions()) inViewMenu |= a == dock->toggleViewAction();
        QVERIFY(inViewMenu);
        QVERIFY(window.keying()->autoKeyAction()->isCheckable());
        QVERIFY(!window.keying()->autoKeyAction()->isChecked());
    }

    // With a graph current, the viewport plays the graph as export bakes it: the head's path
    // equals GraphEvaluator's pose at every 1/30 s of the graph's natural duration.
    void playsTheCurrentGraph()
    {
        open(test::demoDocument());
        const Document& doc = model->document();
        const int g = doc.graphIndex("lamp_performance");
        QVERIFY(g >= 0);
        model->setCurrentGraph(doc.graphs[static_cast<std::size_t>(g)]->id);
        const int head = 3;
        model->setSelectedNodes({doc.scene->nodes[head].id});
        const GraphEvaluator eval(doc, *doc.graphs[static_cast<std::size_t>(g)]);
        const auto& paths = view->motionPaths();
        QCOMPARE(paths.size(), std::size_t(1));
        const auto frames = static_cast<std::size_t>(std::floor(eval.naturalDuration() * 30 + 1e-9)) + 1;
        QCOMPARE(paths[0].points.size(), frames);
        double worst = 0;
        for (std::size_t k = 0; k < frames; ++k) {
            const glm::dvec3 want(world(*doc.scene, eval.evaluate(static_cast<double>(k) / 30), head)[3]);
            worst = std::max(worst, glm::length(want - paths[0].points[k]));
        }
        QVERIFY(worst < 1e-9);
        QVERIFY(frames > 10);
        QVERIFY2(glm::length(paths[0].points.front() - paths[0].points[frames / 2]) > 1e-3, "the graph does not move the head");
        QVERIFY(view->problem().isEmpty());
    }

    // (b) The GPU's skinned positions equal linear blend skinning on the CPU within 1e-4.
    void skinningMatchesTheSpecFormula()
    {
        OpenedDocument opened = openDocumentFile(kRig);
        open(opened.doc);
        const Document& doc = model->document();
        QVERIFY(!doc.clips.empty());
        model->setCurrentClip(doc.clips[0]->id);
        const double t = doc.clips[0]->duration * 0.3;
        model->setTime(t);

        tinygltf::Model gltf;
        tinygltf::TinyGLTF loader;
        std::string err, warn;
        QVERIFY(loader.LoadBinaryFromFile(&gltf, &err, &warn, kRig));
        const Pose pose = sampleClip(*doc.scene, *doc.clips[0], t);
        std::size_t checked = 0;
        double worst = 0, moved = 0;
        for (std::size_t n = 0; n < gltf.nodes.size(); ++n) {
            const tinygltf::Node& node = gltf.nodes[n];
            if (node.mesh < 0 || node.skin < 0) continue;
            const tinygltf::Skin& skin = gltf.skins[static_cast<std::size_t>(node.skin)];
            const std::vector<double> ibm = accessorFloats(gltf, skin.inverseBindMatrices, 16);
            std::vector<glm::dmat4> joint(skin.joints.size());
            for (std::size_t j = 0; j < skin.joints.size(); ++j) {
                glm::dmat4 inv;
                for (int c = 0; c < 16; ++c) inv[c / 4][c % 4] = ibm[j * 16 + static_cast<std::size_t>(c)];
                joint[j] = world(*doc.scene, pose, skin.joints[j]) * inv;  // glTF node i is scene node i
            }
            const auto gpu = view->skinnedPositions(doc.scene->nodes[n].id);
            const auto& prims = gltf.meshes[static_cast<std::size_t>(node.mesh)].primitives;
            QCOMPARE(gpu.size(), prims.size());
            for (std::size_t p = 0; p < prims.size(); ++p) {
                const std::vector<double> pos = accessorFloats(gltf, prims[p].attributes.at("POSITION"), 3);
                const std::vector<double> jo = accessorFloats(gltf, prims[p].attributes.at("JOINTS_0"), 4);
                const std::vector<double> we = accessorFloats(gltf, prims[p].attributes.at("WEIGHTS_0"), 4);
                QCOMPARE(gpu[p].size(), pos.size() / 3);
                for (std::size_t v = 0; v < gpu[p].size(); ++v) {
                    glm::dmat4 skinMatrix(0.0);
                    for (int i = 0; i < 4; ++i)
                        skinMatrix += we[v * 4 + static_cast<std::size_t>(i)] * joint[static_cast<std::size_t>(jo[v * 4 + static_cast<std::size_t>(i)])];
                    const glm::dvec3 bind(pos[v * 3], pos[v * 3 + 1], pos[v * 3 + 2]);
                    const glm::dvec3 want(skinMatrix * glm::dvec4(bind, 1.0));
                    worst = std::max(worst, glm::length(want - glm::dvec3(gpu[p][v])));
                    moved = std::max(moved, glm::length(want - bind));
                    ++checked;
                }
            }
        }
        qInfo("%zu vertices, largest GPU - CPU distance %.3g m, largest move from the bind pose %.3g m", checked, worst, moved);
        QVERIFY(checked > 100);
        QVERIFY2(moved > 0.05, "no joint bends at this time");
        QVERIFY(worst < 1e-4);
    }

    // (c) A click on a node's origin selects it; a click on a mesh selects its node; a
    // click on nothing clears the selection.
    void clickSelects()
    {
        open(test::demoDocument());
        const Document& doc = model->document();
        model->setCurrentClip(doc.clips[0]->id);
        view->frameAll();
        const int head = 3;
        const glm::dvec3 origin(world(*doc.scene, sampleClip(*doc.scene, *doc.clips[0], 0.0), head)[3]);
        const glm::dvec2 at = projected(view->camera(), view->width(), view->height(), origin);
        QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(int(std::lround(at.x)), int(std::lround(at.y))));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{doc.scene->nodes[head].id});
        QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(5, 5));
        QVERIFY(model->selectedNodes().empty());

        OpenedDocument cube = openDocumentFile(KINEMA_SHARED_DIR "/assets/khronos-samples/BoxAnimated.glb");
        model->reset(cube.doc);
        view->frameAll();
        const Document& d = model->document();
        // BoxAnimated: node 0 holds the inner box, node 2 the outer one (by the file). Click
        // a point of the outer box, away from every node origin.
        int outer = -1;
        for (std::size_t i = 0; i < d.scene->nodes.size(); ++i)
            if (view->asset().nodeMesh[i] >= 0) outer = static_cast<int>(i);
        QVERIFY(outer >= 0);
        QVERIFY(!view->asset().meshes.empty());
        // The centre of the mesh's bounds, moved 40% of the way to one corner.
        const auto& prim = view->asset().meshes[static_cast<std::size_t>(view->asset().nodeMesh[static_cast<std::size_t>(outer)])].primitives[0];
        glm::dvec3 lo(1e9), hi(-1e9);
        for (std::size_t k = 0; k < prim.positions.size(); k += 3) {
            const glm::dvec3 p(prim.positions[k], prim.positions[k + 1], prim.positions[k + 2]);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const Pose rest = restPose(*d.scene);
        const glm::dmat4 m = world(*d.scene, rest, outer);
        const glm::dvec3 inside(m * glm::dvec4((lo + hi) * 0.5 + (hi - lo) * glm::dvec3(0.3, 0.3, 0.5), 1.0));
        const glm::dvec2 px = projected(view->camera(), view->width(), view->height(), inside);
        QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(int(std::lround(px.x)), int(std::lround(px.y))));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{d.scene->nodes[static_cast<std::size_t>(outer)].id});
    }

    // A translate gizmo drag with real mouse events and Auto-key on: one undo step that
    // adds a translation track to the clip with a key at the playhead, moving the node's
    // world position along world X only. Undo gives the document back exactly.
    void gizmoDragKeysOneStep()
    {
        open(test::demoDocument());
        QAction autoKey;
        autoKey.setCheckable(true);
        autoKey.setChecked(true);
        view->setAutoKeyAction(&autoKey);
        const Document before = model->document();
        const std::size_t clip = static_cast<std::size_t>(before.clipIndex("nod"));
        model->setCurrentClip(before.clips[clip]->id);
        const int head = 3;
        const NodeId id = before.scene->nodes[head].id;
        model->setSelectedNodes({id});
        model->setTime(0.5);
        view->frameAll();
        view->setGizmoMode(GizmoMode::Translate);
        const auto handle = view->gizmoHandle(0);
        QVERIFY(handle.has_value());
        const std::size_t entries = model->history().size();
        const QPoint from = handle->toPoint();
        QTest::mousePress(view.get(), Qt::LeftButton, {}, from);
        for (int k = 1; k <= 5; ++k) {
            QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(6 * k, 0)), view->mapToGlobal(QPointF(from + QPoint(6 * k, 0))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view.get(), &move);
        }
        QTest::mouseRelease(view.get(), Qt::LeftButton, {}, from + QPoint(30, 0));
        QCOMPARE(model->history().size(), entries + 1);
        const Document& after = model->document();
        const Clip& c = *after.clips[clip];
        const Track* translation = nullptr;
        for (const auto& t : c.tracks)
            if (t->node == id && t->kind == TrackKind::Translation) translation = &*t;
        QVERIFY(translation);
        for (const auto& curve : translation->curves) {
            QCOMPARE(curve->keys.size(), std::size_t(1));
            QCOMPARE(curve->keys[0].time, 0.5);
        }
        const glm::dvec3 was(world(*before.scene, sampleClip(*before.scene, *before.clips[clip], 0.5), head)[3]);
        const glm::dvec3 now(world(*after.scene, sampleClip(*after.scene, c, 0.5), head)[3]);
        qInfo("the head moved by (%.6f, %.6f, %.6f)", now.x - was.x, now.y - was.y, now.z - was.z);
        QVERIFY(std::abs(now.x - was.x) > 1e-3);
        QVERIFY(std::abs(now.y - was.y) < 1e-9 && std::abs(now.z - was.z) < 1e-9);
        QVERIFY(model->undo());
        QVERIFY(model->document() == before);

        // Auto-key off: the rest transform changes, no track is added.
        autoKey.setChecked(false);
        QTest::mousePress(view.get(), Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(20, 0)), view->mapToGlobal(QPointF(from + QPoint(20, 0))), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view.get(), &move);
        QTest::mouseRelease(view.get(), Qt::LeftButton, {}, from + QPoint(20, 0));
        QCOMPARE(model->history().size(), entries + 1);
        QCOMPARE(model->document().clips[clip]->tracks.size(), before.clips[clip]->tracks.size());
        QVERIFY(model->document().scene->nodes[head].translation != before.scene->nodes[head].translation);
    }

    // An edit of one key of the upper arm's Euler track: the viewport follows it by overlaying
    // the track (the head's motion path is model/evaluate's of the edited clip, and differs
    // from the one before), then, kSettleMs after the edit, rebuilds the clip's runtime form
    // off the GUI thread and shows the same pose from it.
    void editFollowedThenSettled()
    {
        open(test::demoDocument());
        const Document before = model->document();
        const std::size_t clip = static_cast<std::size_t>(before.clipIndex("nod"));
        model->setCurrentClip(before.clips[clip]->id);
        const int head = 3;
        const NodeId id = before.scene->nodes[head].id;
        model->setSelectedNodes({id});
        const Clip& c = *before.clips[clip];
        std::size_t track = c.tracks.size();
        for (std::size_t i = 0; i < c.tracks.size(); ++i)
            if (c.tracks[i]->node == before.scene->nodes[2].id && !c.tracks[i]->curves.empty()) track = i;
        QVERIFY(track < c.tracks.size());
        const CurveRef ref{clip, track, 0};
        const auto frames = static_cast<std::size_t>(std::floor(c.duration * c.fps + 1e-9)) + 1;
        const auto pathError = [&](const Document& doc) {
            const auto& paths = view->motionPaths();
            double worst = 0;
            for (std::size_t k = 0; k < frames; ++k) {
                const double t = static_cast<double>(k) / c.fps;
                const glm::dvec3 want(world(*doc.scene, sampleClip(*doc.scene, *doc.clips[clip], t), head)[3]);
                worst = std::max(worst, glm::length(want - paths[0].points[k]));
            }
            return worst;
        };
        QVERIFY(pathError(before) < 1e-9);
        model->push(moveKeys(before, ref, {curveAt(before, ref).keys.size() / 2}, 0, 0.3).doc, "Move key");
        const Document edited = model->document();
        QCOMPARE(view->overlaidPoseTracks(), std::size_t(1));
        QVERIFY(pathError(edited) < 1e-9);
        QVERIFY2(pathError(before) > 1e-3, "the edit does not move the head's path");
        QTRY_COMPARE_WITH_TIMEOUT(view->overlaidPoseTracks(), std::size_t(0), 10000);
        model->setTime(0.25);
        model->setSelectedNodes({});  // the paths are drawn again from the rebuilt form
        model->setSelectedNodes({id});
        QVERIFY(pathError(edited) < 1e-9);
    }
};

QTEST_MAIN(ViewportTest)
#include "viewport_test.moc"
