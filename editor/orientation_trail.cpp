#include "editor/orientation_trail.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/evaluate.h"

namespace kinema::editor {

namespace {
const std::array<glm::vec3, 3> kAxisColour = {glm::vec3{0.95f, 0.3f, 0.3f}, glm::vec3{0.4f, 0.9f, 0.35f}, glm::vec3{0.35f, 0.55f, 1.0f}};
const glm::vec3 kJumpColour{1.0f, 0.15f, 0.3f};

// The angle of the turn between two orthonormal frames: acos((trace(A^T B) - 1) / 2).
double turnDegrees(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b)
{
    const double trace = glm::dot(a[0], b[0]) + glm::dot(a[1], b[1]) + glm::dot(a[2], b[2]);
    return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) * 180 / std::numbers::pi;
}
}  // namespace

OrientationTrail orientationTrail(const Document& doc, const TrackRef& ref, const OrientationTrailOptions& options)
{
    OrientationTrail trail;
    if (ref.clip >= doc.clips.size()) return trail;
    const Clip& clip = *doc.clips[ref.clip];
    if (ref.track >= clip.tracks.size()) return trail;
    const Track& track = *clip.tracks[ref.track];
    if (track.kind != TrackKind::EulerRotation && track.kind != TrackKind::QuatRotation) return trail;
    const Scene& scene = *doc.scene;
    const int node = scene.indexOf(track.node);
    if (node < 0) return trail;
    trail.node = node;
    const double duration = std::max(0.0, clip.duration);
    const double fps = clip.fps > 0 ? clip.fps : 30;
    const double step = std::max(1.0 / fps, duration / static_cast<double>(std::max<std::size_t>(1, options.maxFrames)));
    const auto frames = static_cast<std::size_t>(std::floor(duration / step + 1e-9));
    for (std::size_t k = 0; k <= frames; ++k) trail.times.push_back(std::min(duration, static_cast<double>(k) * step));
    if (trail.times.back() < duration - 1e-9) trail.times.push_back(duration);  // the clip's end, off the frame grid
    const ClipBinding binding = bindClip(scene, clip);
    const Pose rest = restPose(scene);
    for (std::size_t k = 0; k < trail.times.size(); ++k) {
        Pose pose = rest;
        applyClip(clip, binding, trail.times[k], pose);
        const Quat& q = pose.nodes[static_cast<std::size_t>(node)].rotation;
        const glm::dmat3 r = glm::mat3_cast(glm::normalize(glm::dquat(q.w, q.x, q.y, q.z)));
        trail.axes.push_back({r[0], r[1], r[2]});
        if (k > 0) {
            const double turn = turnDegrees(trail.axes[k - 1], trail.axes[k]);
            trail.sweptDegrees += turn;
            if (turn > options.jumpDegrees) trail.jumps.push_back(k);
        }
    }
    return trail;
}

std::vector<std::array<glm::dvec3, 3>> trailTips(const OrientationTrail& trail, const glm::dmat4& parentWorld, const glm::dvec3& origin,
                                                 double length)
{
    glm::dmat3 parent;
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 column(parentWorld[a]);
        const double n = glm::length(column);
        parent[a] = n > 0 ? column / n : glm::dvec3(0);
    }
    std::vector<std::array<glm::dvec3, 3>> tips;
    tips.reserve(trail.axes.size());
    for (const auto& axes : trail.axes)
        tips.push_back({origin + length * (parent * axes[0]), origin + length * (parent * axes[1]), origin + length * (parent * axes[2])});
    return tips;
}

void addOrientationTrail(std::vector<LineVertex>& out, const OrientationTrail& trail, const glm::dmat4& parentWorld, const glm::dvec3& origin,
                         double length, double tick)
{
    if (trail.node < 0) return;
    const auto tips = trailTips(trail, parentWorld, origin, length);
    std::size_t j = 0;
    for (std::size_t k = 0; k < tips.size(); ++k) {
        const bool jump = j < trail.jumps.size() && trail.jumps[j] == k;
        if (jump) ++j;
        for (std::size_t a = 0; a < 3; ++a) {
            if (k > 0) addLine(out, tips[k - 1][a], tips[k][a], jump ? kJumpColour : kAxisColour[a]);
            // A tick towards the origin: the frames' spacing shows the speed.
            addLine(out, tips[k][a], tips[k][a] + (tick / length) * (origin - tips[k][a]), kAxisColour[a] * 0.7f);
        }
    }
}

}  // namespace kinema::editor
