#pragma once
// The 3D viewport (docs/VIEWPORT.md): a QOpenGLWidget (OpenGL 3.3 core, Kinema's shaders
// in editor/viewport_shaders.h) that draws the document's scene posed at the document
// model's time by the timeline's content (editor/viewport_pose.h): imported meshes with
// their base colour and texture, skinned on the GPU, morphed by their weights; nodes
// without a mesh as axes, joints as bones; a grid and a view-axis gizmo.
//
// Orbit, pan and zoom follow the navigation setting (editor/curve_view.h Navigation): Blender
// middle drag orbits, Shift+middle pans, Ctrl+middle and the wheel zoom (Alt+left orbits
// too, its emulated three-button mouse); Maya Alt+left orbits, Alt+middle pans, Alt+right
// and the wheel zoom. F frames the selected nodes, Home frames all. A left click selects the
// node under the cursor (Shift adds), in the document model's selection that every panel
// shares. Q hides the gizmo; W, E, R pick the translate, rotate and scale gizmo of the active node; T toggles
// local and world axes; P shows or hides the selected nodes' motion paths (a tick at
// every frame, diagnose's findings on the node's tracks marked in red); a gizmo drag is one undo step (editor/pose_edits.h).
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>
#include <QPointer>
#include <QThread>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

#include "editor/curve_view.h"
#include "editor/viewport_camera.h"
#include "editor/viewport_frame.h"
#include "editor/viewport_gizmo.h"
#include "editor/viewport_gpu.h"
#include "editor/orientation_trail.h"
#include "editor/viewport_paths.h"
#include "editor/viewport_pose.h"
#include "io/render_asset.h"

class QAction;
class QOpenGLShaderProgram;

namespace kinema::editor {

class DocumentModel;

class Viewport : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
    Q_OBJECT
public:
    explicit Viewport(DocumentModel& model, QWidget* parent = nullptr);
    ~Viewport() override;

    OrbitCamera& camera() { return camera_; }
    const OrbitCamera& camera() const { return camera_; }
    void setNavigation(Navigation navigation) { navigation_ = navigation; }
    void setShowGrid(bool on);
    // Q hides the gizmo (select only), W, E, R show it again.
    void setShowGizmo(bool on);
    bool showGizmo() const { return showGizmo_; }
    // Motion paths of the selected nodes over what the timeline plays (on by default; P).
    void setShowPaths(bool on);
    bool showPaths() const { return showPaths_; }
    const std::vector<MotionPath>& motionPaths();
    // The orientation trail of this rotation track (editor/orientation_trail.h), shown with
    // the motion paths (P) while its clip is the current one; nullopt: none.
    void setTrailTrack(std::optional<TrackRef> track);
    const OrientationTrail& orientationTrail();
    // The length of a node's drawn axes, in metres (from the scene's size at rest).
    double axisLength() const { return axisLength_; }
    const RenderAsset& asset() const { return *asset_; }
    // Why the current graph is not played ("" when it is).
    QString problem() const;

    void frameAll();
    void frameSelected();

    // The node drawn under a widget position (0: none): a node's origin or bone within
    // 8 pixels, else the mesh under it.
    NodeId nodeAt(QPoint position);
    // The world positions the GPU's skinning gives the vertices of `node`'s mesh at the
    // model's time, read back with transform feedback: one list per primitive.
    std::vector<std::vector<glm::vec3>> skinnedPositions(NodeId node);
    // Draws one frame now and waits for the GL to finish it (the benchmark's frame).
    void renderFrame();
    // Tracks the pose overlays on the clip's runtime form (editor/viewport_pose.h); 0 once
    // the form is rebuilt, kSettleMs after edits stop, off the GUI thread.
    std::size_t overlaidPoseTracks() const { return poses_.overlaidTracks(); }
    static constexpr int kSettleMs = 300;

    // Gizmos. The drag writes a key at the playhead into the current clip when `autoKey`
    // is checked (making the track when there is none), else the node's rest transform.
    void setAutoKeyAction(QAction* autoKey) { autoKey_ = autoKey; }
    GizmoMode gizmoMode() const { return gizmo_.mode; }
    void setGizmoMode(GizmoMode mode);
    bool gizmoLocal() const { return gizmo_.local; }
    void setGizmoLocal(bool local);
    // Where handle `axis` (0..2) of the active node's gizmo is on screen, for tests and for
    // people who script the editor; nullopt when there is no gizmo.
    std::optional<QPointF> gizmoHandle(int axis);

signals:
    void edited(const QString& label);
    void reported(const QString& message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    enum class Drag { None, Click, Orbit, Pan, Zoom, Gizmo };
    void documentChanged();
    void settlePose();
    void refreshAsset();
    const FrameData& frame();
    glm::dmat4 viewProjection() const;
    double gizmoLength() const;
    glm::dvec2 project(const glm::dvec3& world) const;  // widget pixels, y down
    void drawMeshes(const FrameData& f, bool pick);
    void drawLines(const std::vector<LineVertex>& lines, const glm::mat4& viewProjection);
    void drawViewAxes();
    void sceneLines(const FrameData& f, std::vector<LineVertex>& out) const;
    void bindMesh(const FrameData& f, std::size_t node, GpuPrimitive& p, bool pick);
    bool startGizmo(QPoint at);
    void dragGizmo(QPoint at);
    void endGizmo();

    DocumentModel& model_;
    OrbitCamera camera_;
    Navigation navigation_ = Navigation::Blender;
    PoseSource poses_;
    QTimer settleTimer_;             // restarted by every edit the pose overlays
    QPointer<QThread> settleThread_;  // building the clip's runtime form (a child: waited for)
    std::shared_ptr<const RenderAsset> asset_;
    Cow<SourceAsset> assetSource_;
    Cow<Scene> assetScene_;
    bool assetUploaded_ = false;
    GpuAsset gpu_;
    std::unique_ptr<QOpenGLShaderProgram> meshProgram_, lineProgram_;
    GLuint lineVao_ = 0, lineVbo_ = 0;
    FrameData frame_;
    bool frameValid_ = false;
    double frameTime_ = 0;
    double axisLength_ = 0.1;
    double sceneRadius_ = 1.0;
    bool showGrid_ = true;
    bool showGizmo_ = true;
    bool showPaths_ = true;
    std::vector<MotionPath> paths_;
    bool pathsValid_ = false;
    std::optional<TrackRef> trailTrack_;
    OrientationTrail trail_;
    bool trailValid_ = false;
    std::vector<Finding> findings_;
    bool findingsValid_ = false;
    bool glReady_ = false;
    std::vector<float> morphScratch_, morphNormalScratch_;
    // Input.
    Drag drag_ = Drag::None;
    QPoint pressAt_, lastAt_;
    Qt::KeyboardModifiers pressModifiers_;
    GizmoState gizmo_;
    Document dragStart_;  // the gizmo drag's edits start from it
    bool gizmoPushed_ = false;
    QAction* autoKey_ = nullptr;
};

}  // namespace kinema::editor
