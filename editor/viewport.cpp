#include "editor/viewport.h"

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QOpenGLShaderProgram>
#include <QPainter>
#include <QWheelEvent>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>

#include "editor/document_model.h"
#include "editor/shown_pose.h"
#include "editor/viewport_shaders.h"
#include "io/subdivision_mark.h"

namespace kinema::editor {

Viewport::Viewport(DocumentModel& model, QWidget* parent)
    : QOpenGLWidget(parent), model_(model), asset_(std::make_shared<RenderAsset>())
{
    setObjectName(QStringLiteral("viewport"));
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(240, 320);
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    setFormat(format);
    const auto redraw = [this] {
        frameValid_ = false;
        update();
    };
    connect(&model_, &DocumentModel::documentReset, this, [this] {
        documentChanged();
        frameAll();
    });
    connect(&model_, &DocumentModel::documentChanged, this, &Viewport::documentChanged);
    settleTimer_.setSingleShot(true);
    settleTimer_.setInterval(kSettleMs);
    connect(&settleTimer_, &QTimer::timeout, this, &Viewport::settlePose);
    connect(&model_, &DocumentModel::currentClipChanged, this, &Viewport::documentChanged);
    connect(&model_, &DocumentModel::currentGraphChanged, this, &Viewport::documentChanged);
    connect(&model_, &DocumentModel::watchedGraphNodeChanged, this, &Viewport::documentChanged);
    connect(&model_, &DocumentModel::timeChanged, this, redraw);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, [this, redraw] {
        pathsValid_ = false;
        redraw();
    });
    documentChanged();
    frameAll();
}

Viewport::~Viewport()
{
    if (settleThread_) settleThread_->wait();  // it reads only its own copies; wait before deleting it
    if (!glReady_) return;
    makeCurrent();
    gpu_.release(*this);
    glDeleteVertexArrays(1, &lineVao_);
    glDeleteBuffers(1, &lineVbo_);
    meshProgram_.reset();
    lineProgram_.reset();
    doneCurrent();
}

QString Viewport::problem() const { return QString::fromStdString(poses_.problem()); }

void Viewport::setShowGrid(bool on)
{
    showGrid_ = on;
    update();
}

void Viewport::setShowGizmo(bool on)
{
    showGizmo_ = on;
    update();
}

void Viewport::setShowPaths(bool on)
{
    showPaths_ = on;
    update();
}

const std::vector<MotionPath>& Viewport::motionPaths()
{
    if (pathsValid_) return paths_;
    const Document& doc = model_.document();
    std::vector<int> nodes;
    for (NodeId id : model_.selectedNodes()) nodes.push_back(doc.scene->indexOf(id));
    const int clip = model_.currentGraphIndex() >= 0 ? -1 : model_.currentClipIndex();
    if (!nodes.empty() && clip >= 0 && !findingsValid_) {
        findings_ = diagnose(doc);
        findingsValid_ = true;
    }
    const double fps = model_.clip() && model_.currentGraphIndex() < 0 ? model_.clip()->fps : 30.0;
    paths_ = editor::motionPaths(*doc.scene, poses_, nodes, poses_.end(), fps, doc, clip, findings_);
    pathsValid_ = true;
    return paths_;
}

void Viewport::setTrailTrack(std::optional<TrackRef> track)
{
    if (track == trailTrack_) return;
    trailTrack_ = track;
    trailValid_ = false;
    update();
}

const OrientationTrail& Viewport::orientationTrail()
{
    if (trailValid_) return trail_;
    trail_ = {};
    if (trailTrack_ && model_.currentGraphIndex() < 0 && model_.currentClipIndex() == static_cast<int>(trailTrack_->clip))
        trail_ = editor::orientationTrail(model_.document(), *trailTrack_);
    trailValid_ = true;
    return trail_;
}

void Viewport::documentChanged()
{
    pathsValid_ = false;
    trailValid_ = false;
    findingsValid_ = false;
    const Document& doc = model_.document();
    setShownContent(poses_, model_);  // the current graph (or its watched node), else the clip
    if (poses_.overlaidTracks() > 0) settleTimer_.start();
    if (!(doc.source == assetSource_) || doc.scene->nodes.size() != assetScene_->nodes.size()) refreshAsset();
    frameValid_ = false;
    update();
}

// The clip's runtime form rebuilt once edits stop, so the overlay never lives long
// (docs/VIEWPORT.md "Following edits"). Off the GUI thread: on a large clip the build takes
// seconds (docs/PERFORMANCE.md), and the overlay shows the same pose meanwhile. The worker
// gets copies of immutable values only; an edit made while it builds makes adopt() refuse
// the result, and the timer, restarted by that edit, tries again.
void Viewport::settlePose()
{
    if (settleThread_) {
        settleTimer_.start();
        return;
    }
    const std::optional<PoseSource::Rebuild> wanted = poses_.rebuildWanted();
    if (!wanted) return;
    auto built = std::make_shared<std::optional<PlaybackClip>>();
    QThread* thread = QThread::create([what = *wanted, built] {
        try {
            *built = PoseSource::buildPlayback(what);
        } catch (const std::exception&) {  // out of memory: keep the overlay, which shows the same pose
        }
    });
    thread->setParent(this);
    settleThread_ = thread;
    connect(thread, &QThread::finished, this, [this, thread, what = *wanted, built] {
        thread->deleteLater();
        if (*built && poses_.adopt(what, std::move(**built))) {
            frameValid_ = false;
            update();
        }
    });
    thread->start(QThread::LowPriority);
}

void Viewport::refreshAsset()
{
    const Document& doc = model_.document();
    assetSource_ = doc.source;
    assetScene_ = doc.scene;
    // Meshes marked as subdivision cages drawn refined to their preview level (docs/VIEWPORT.md).
    asset_ = std::make_shared<RenderAsset>(subdivideAsset(renderAsset(*doc.source, *doc.scene), subdivisionMarks(*doc.source), {}));
    assetUploaded_ = false;
    // What cannot be drawn is said once, in the status bar (each names the object).
    if (!asset_->warnings.empty()) {
        const QString more = asset_->warnings.size() > 1 ? tr(" (and %1 more)").arg(asset_->warnings.size() - 1) : QString();
        emit reported(tr("Viewport: %1%2").arg(QString::fromStdString(asset_->warnings.front()), more));
    }
    // Axes a tenth of the scene's size at rest: readable on a lamp and on a city.
    std::vector<int> all(doc.scene->nodes.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const FrameData rest = frameData(*doc.scene, *asset_, restPose(*doc.scene));
    sceneRadius_ = boundsOf(*doc.scene, *asset_, rest, all).radius;
    axisLength_ = std::max(0.01, sceneRadius_ * 0.12);
}

const FrameData& Viewport::frame()
{
    if (!frameValid_ || frameTime_ != model_.time()) {
        frame_ = frameData(*model_.document().scene, *asset_, poses_.at(model_.time()));
        frameTime_ = model_.time();
        frameValid_ = true;
    }
    return frame_;
}

void Viewport::frameAll()
{
    const Scene& scene = *model_.document().scene;
    std::vector<int> all(scene.nodes.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const Bounds b = boundsOf(scene, *asset_, frame(), all);
    camera_.frame(b.centre, b.radius);
    update();
}

void Viewport::frameSelected()
{
    const Scene& scene = *model_.document().scene;
    std::vector<int> nodes;
    for (NodeId id : model_.selectedNodes()) nodes.push_back(scene.indexOf(id));
    if (nodes.empty()) return frameAll();
    const Bounds b = boundsOf(scene, *asset_, frame(), nodes);
    camera_.frame(b.centre, std::max(b.radius, axisLength_ * 2));
    update();
}

glm::dmat4 Viewport::viewProjection() const
{
    const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
    return camera_.projection(aspect) * camera_.view();
}

glm::dvec2 Viewport::project(const glm::dvec3& world) const
{
    const glm::dvec4 clip = viewProjection() * glm::dvec4(world, 1.0);
    if (clip.w <= 1e-9) return {-1e6, -1e6};
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * width(), (0.5 - ndc.y * 0.5) * height()};
}

// --- GL ---

void Viewport::initializeGL()
{
    if (!initializeOpenGLFunctions()) {
        qWarning("viewport: OpenGL 3.3 core is not available");
        return;
    }
    meshProgram_ = std::make_unique<QOpenGLShaderProgram>();
    meshProgram_->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kMeshVertex);
    meshProgram_->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kMeshFragment);
    const char* captured[] = {"vWorld"};  // what skinnedPositions() reads back
    glTransformFeedbackVaryings(meshProgram_->programId(), 1, captured, GL_INTERLEAVED_ATTRIBS);
    if (!meshProgram_->link()) qWarning("viewport: mesh shader: %s", qPrintable(meshProgram_->log()));
    lineProgram_ = std::make_unique<QOpenGLShaderProgram>();
    lineProgram_->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kLineVertex);
    lineProgram_->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kLineFragment);
    if (!lineProgram_->link()) qWarning("viewport: line shader: %s", qPrintable(lineProgram_->log()));
    glGenVertexArrays(1, &lineVao_);
    glGenBuffers(1, &lineVbo_);
    glBindVertexArray(lineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(sizeof(glm::vec3)));
    glBindVertexArray(0);
    glReady_ = true;
    assetUploaded_ = false;
}

void Viewport::bindMesh(const FrameData& f, std::size_t node, GpuPrimitive& p, bool pick)
{
    const RenderPrimitive& rp = asset_->meshes[p.mesh].primitives[p.primitive];
    const int skin = asset_->nodeSkin[node];
    const bool skinned = p.skinned && skin >= 0;
    meshProgram_->setUniformValue("uSkinned", skinned);
    const glm::mat4 model(f.world[node]);
    glUniformMatrix4fv(meshProgram_->uniformLocation("uModel"), 1, GL_FALSE, glm::value_ptr(model));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, skinned ? gpu_.jointTexture(static_cast<std::size_t>(skin)) : 0);
    const GLuint image = pick ? 0 : gpu_.image(rp.image);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, image);
    meshProgram_->setUniformValue("uTextured", image != 0);
    if (p.morphs && !f.morphWeights[node].empty()) {
        morphed(rp, f.morphWeights[node], morphScratch_, morphNormalScratch_);
        gpu_.updateMorph(*this, p, morphScratch_, morphNormalScratch_);
    }
}

void Viewport::drawMeshes(const FrameData& f, bool pick)
{
    if (asset_->empty()) return;
    meshProgram_->bind();
    const glm::mat4 vp(viewProjection());
    glUniformMatrix4fv(meshProgram_->uniformLocation("uViewProjection"), 1, GL_FALSE, glm::value_ptr(vp));
    const glm::vec3 eye(camera_.eye());
    glUniform3fv(meshProgram_->uniformLocation("uEye"), 1, glm::value_ptr(eye));
    meshProgram_->setUniformValue("uPick", pick);
    meshProgram_->setUniformValue("uBaseTexture", 0);
    meshProgram_->setUniformValue("uJointTexture", 1);
    for (std::size_t s = 0; s < f.joints.size(); ++s) gpu_.updateJoints(*this, s, f.joints[s]);
    const auto& selected = model_.selectedNodes();
    const Scene& scene = *model_.document().scene;
    for (std::size_t node = 0; node < asset_->nodeMesh.size() && node < f.world.size(); ++node) {
        const int m = asset_->nodeMesh[node];
        if (m < 0) continue;
        const NodeId id = scene.nodes[node].id;
        const bool isSelected = std::find(selected.begin(), selected.end(), id) != selected.end();
        meshProgram_->setUniformValue("uHighlight", isSelected);
        const auto [first, last] = gpu_.meshRange(static_cast<std::size_t>(m));
        for (std::size_t k = first; k < last; ++k) {
            GpuPrimitive& p = gpu_.primitives()[k];
            bindMesh(f, node, p, pick);
            if (pick) {
                const unsigned v = static_cast<unsigned>(node + 1);
                meshProgram_->setUniformValue("uBaseColor", QVector4D(static_cast<float>(v & 0xff) / 255.0f, static_cast<float>((v >> 8) & 0xff) / 255.0f,
                                                                      static_cast<float>((v >> 16) & 0xff) / 255.0f, 1.0f));
            } else {
                const glm::vec4 c = asset_->meshes[p.mesh].primitives[p.primitive].baseColor;
                meshProgram_->setUniformValue("uBaseColor", QVector4D(c.r, c.g, c.b, c.a));
            }
            glBindVertexArray(p.vao);
            glDrawElements(GL_TRIANGLES, p.indexCount, GL_UNSIGNED_INT, nullptr);
        }
    }
    glBindVertexArray(0);
    meshProgram_->release();
}

void Viewport::drawLines(const std::vector<LineVertex>& lines, const glm::mat4& vp)
{
    if (lines.empty()) return;
    lineProgram_->bind();
    glUniformMatrix4fv(lineProgram_->uniformLocation("uViewProjection"), 1, GL_FALSE, glm::value_ptr(vp));
    glBindVertexArray(lineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(LineVertex)), lines.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
    glBindVertexArray(0);
    lineProgram_->release();
}

void Viewport::sceneLines(const FrameData& f, std::vector<LineVertex>& out) const
{
    const Scene& scene = *model_.document().scene;
    const auto& selected = model_.selectedNodes();
    std::vector<char> joint(scene.nodes.size(), 0);
    for (const RenderSkin& s : asset_->skins)
        for (int j : s.joints)
            if (j >= 0 && static_cast<std::size_t>(j) < joint.size()) joint[static_cast<std::size_t>(j)] = 1;
    const NodeLookup lookup(scene);
    std::vector<char> hasJointChild(scene.nodes.size(), 0);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const int p = lookup.indexOf(scene.nodes[i].parent);
        if (p < 0) continue;
        if (!joint[i] || !joint[static_cast<std::size_t>(p)]) {
            // Any other parent and child: a thin link, so a rig without a skin reads as one.
            addLine(out, glm::dvec3(f.world[static_cast<std::size_t>(p)][3]), glm::dvec3(f.world[i][3]), kLinkColour);
            continue;
        }
        hasJointChild[static_cast<std::size_t>(p)] = 1;
        // A bone from the parent joint to this one, drawn in the parent's colour: selecting a
        // joint lights the bones that leave it, as in Blender.
        const bool sel = std::find(selected.begin(), selected.end(), scene.nodes[static_cast<std::size_t>(p)].id) != selected.end();
        addLine(out, glm::dvec3(f.world[static_cast<std::size_t>(p)][3]), glm::dvec3(f.world[i][3]), sel ? kSelectedColour : kBoneColour);
    }
    // The selected nodes' axes last, on top of everything else.
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
            const bool sel = std::find(selected.begin(), selected.end(), scene.nodes[i].id) != selected.end();
            if (sel != (pass == 1)) continue;
            const bool hasMesh = i < asset_->nodeMesh.size() && asset_->nodeMesh[i] >= 0;
            if (hasMesh && !sel) continue;
            if (joint[i] && hasJointChild[i] && !sel) continue;
            addAxes(out, f.world[i], joint[i] ? axisLength_ * 0.5 : axisLength_, sel);
        }
}

void Viewport::drawViewAxes()
{
    // A corner square with the camera's rotation only: which way X, Y and Z point.
    const int side = 90;
    const qreal dpr = devicePixelRatioF();
    glViewport(0, 0, static_cast<GLsizei>(side * dpr), static_cast<GLsizei>(side * dpr));
    glDisable(GL_DEPTH_TEST);
    glm::dmat4 rot = camera_.view();
    rot[3] = glm::dvec4(0, 0, 0, 1);
    const glm::mat4 vp(glm::ortho(-1.3, 1.3, -1.3, 1.3, -2.0, 2.0) * rot);
    std::vector<LineVertex> axes;
    addAxes(axes, glm::dmat4(1.0), 1.0, false);
    drawLines(axes, vp);
    glViewport(0, 0, static_cast<GLsizei>(width() * dpr), static_cast<GLsizei>(height() * dpr));
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const char* names[3] = {"X", "Y", "Z"};
    const QColor colours[3] = {QColor(230, 64, 64), QColor(90, 217, 77), QColor(77, 115, 242)};
    for (int a = 0; a < 3; ++a) {
        glm::dvec4 tip = glm::dmat4(vp) * glm::dvec4(a == 0, a == 1, a == 2, 1.0);
        const QPointF at((tip.x * 0.5 + 0.5) * side - 4, height() - (tip.y * 0.5 + 0.5) * side + 5);
        painter.setPen(colours[a]);
        painter.drawText(at, QString::fromLatin1(names[a]));
    }
    const QString text = problem();
    if (!text.isEmpty()) {
        painter.setPen(QColor(240, 170, 90));
        painter.drawText(QRectF(8, 8, width() - 16, 40), Qt::TextWordWrap, tr("Graph not played: %1").arg(text));
    }
}

void Viewport::paintGL()
{
    if (!glReady_) return;
    if (!assetUploaded_) {
        gpu_.upload(*this, *asset_);
        assetUploaded_ = true;
    }
    const FrameData& f = frame();
    const qreal dpr = devicePixelRatioF();
    glViewport(0, 0, static_cast<GLsizei>(width() * dpr), static_cast<GLsizei>(height() * dpr));
    glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    drawMeshes(f, false);
    const glm::mat4 vp(viewProjection());
    std::vector<LineVertex> lines;
    if (showGrid_) {
        // A line every power of ten below the scene's size, ten each way.
        const double step = std::pow(10.0, std::floor(std::log10(std::max(1e-3, sceneRadius_ * 0.5))));
        addGrid(lines, step * 10, step);
        drawLines(lines, vp);
        lines.clear();
    }
    // Axes and bones show through meshes: they are what is picked and posed.
    // The gizmo first: the selected node's own axes stay on top of it.
    glDisable(GL_DEPTH_TEST);
    const int active = model_.document().scene->indexOf(model_.activeNode());
    if (active >= 0 && showGizmo_)
        addGizmo(lines, gizmo_.mode, f.world[static_cast<std::size_t>(active)], gizmo_.local && gizmo_.mode != GizmoMode::Scale, gizmoLength(),
                 drag_ == Drag::Gizmo ? gizmo_.axis : -1);
    if (showPaths_)
        for (const MotionPath& path : motionPaths()) addMotionPath(lines, path, axisLength_ * 0.06);
    // The trail round the node where it is now, in its parent's frame now (beyond its own axes).
    if (const OrientationTrail& trail = orientationTrail(); showPaths_ && trail.node >= 0) {
        const Scene& scene = *model_.document().scene;
        const int parent = scene.indexOf(scene.nodes[static_cast<std::size_t>(trail.node)].parent);
        const glm::dmat4 parentWorld = parent >= 0 ? f.world[static_cast<std::size_t>(parent)] : glm::dmat4(1);
        addOrientationTrail(lines, trail, parentWorld, glm::dvec3(f.world[static_cast<std::size_t>(trail.node)][3]), axisLength_ * 1.6,
                            axisLength_ * 0.12);
    }
    sceneLines(f, lines);
    drawLines(lines, vp);
    drawViewAxes();
}

double Viewport::gizmoLength() const
{
    // 110 pixels on screen at the camera's target distance.
    return camera_.distance * std::tan(camera_.fovY / 2) * 2 * 110.0 / std::max(1, height());
}

void Viewport::renderFrame()
{
    frameValid_ = false;
    makeCurrent();
    paintGL();
    glFinish();
    doneCurrent();
}

// --- picking ---

NodeId Viewport::nodeAt(QPoint position)
{
    const Scene& scene = *model_.document().scene;
    const FrameData& f = frame();
    const glm::dvec2 at(position.x(), position.y());
    int best = -1;
    double bestDistance = 8.0;
    for (std::size_t i = 0; i < scene.nodes.size() && i < f.world.size(); ++i) {
        const double d = glm::length(project(glm::dvec3(f.world[i][3])) - at);
        if (d < bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    if (best >= 0) return scene.nodes[static_cast<std::size_t>(best)].id;
    if (asset_->empty() || !glReady_) return kNoNode;
    // The mesh under the cursor: each mesh node drawn in its own colour, one pixel read.
    makeCurrent();
    const qreal dpr = devicePixelRatioF();
    const QSize size(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    QOpenGLFramebufferObject fbo(size, QOpenGLFramebufferObject::Depth);
    fbo.bind();
    glViewport(0, 0, size.width(), size.height());
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    if (!assetUploaded_) {
        gpu_.upload(*this, *asset_);
        assetUploaded_ = true;
    }
    drawMeshes(f, true);
    unsigned char rgba[4] = {0, 0, 0, 0};
    glReadPixels(static_cast<GLint>(position.x() * dpr), static_cast<GLint>(size.height() - 1 - position.y() * dpr), 1, 1, GL_RGBA,
                 GL_UNSIGNED_BYTE, rgba);
    fbo.release();
    doneCurrent();
    const unsigned v = rgba[0] | (rgba[1] << 8) | (rgba[2] << 16);
    if (v == 0 || v > scene.nodes.size()) return kNoNode;
    return scene.nodes[v - 1].id;
}

std::vector<std::vector<glm::vec3>> Viewport::skinnedPositions(NodeId id)
{
    std::vector<std::vector<glm::vec3>> out;
    const int node = model_.document().scene->indexOf(id);
    if (node < 0 || !glReady_ || asset_->nodeMesh[static_cast<std::size_t>(node)] < 0) return out;
    makeCurrent();
    if (!assetUploaded_) {
        gpu_.upload(*this, *asset_);
        assetUploaded_ = true;
    }
    frameValid_ = false;
    const FrameData& f = frame();
    meshProgram_->bind();
    meshProgram_->setUniformValue("uJointTexture", 1);
    for (std::size_t s = 0; s < f.joints.size(); ++s) gpu_.updateJoints(*this, s, f.joints[s]);
    glEnable(GL_RASTERIZER_DISCARD);
    const auto [first, last] = gpu_.meshRange(static_cast<std::size_t>(asset_->nodeMesh[static_cast<std::size_t>(node)]));
    for (std::size_t k = first; k < last; ++k) {
        GpuPrimitive& p = gpu_.primitives()[k];
        const std::size_t n = asset_->meshes[p.mesh].primitives[p.primitive].vertexCount();
        bindMesh(f, static_cast<std::size_t>(node), p, true);
        GLuint feedback = 0;
        glGenBuffers(1, &feedback);
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(n * sizeof(glm::vec3)), nullptr, GL_STATIC_READ);
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
        glBindVertexArray(p.vao);
        glBeginTransformFeedback(GL_POINTS);
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
        glEndTransformFeedback();
        glBindVertexArray(0);
        std::vector<glm::vec3> positions(n);
        glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(glm::vec3)), positions.data());
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
        glDeleteBuffers(1, &feedback);
        out.push_back(std::move(positions));
    }
    glDisable(GL_RASTERIZER_DISCARD);
    meshProgram_->release();
    doneCurrent();
    return out;
}

}  // namespace kinema::editor
