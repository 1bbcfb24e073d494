#include "editor/viewport_paths.h"

#include <algorithm>
#include <cmath>

#include "model/world_transform.h"

namespace kinema::editor {

namespace {

const glm::vec3 kPathColour{0.95f, 0.85f, 0.35f};
const glm::vec3 kFindingColour{1.0f, 0.2f, 0.35f};

void cross(std::vector<LineVertex>& out, const glm::dvec3& p, double s, const glm::vec3& colour)
{
    addLine(out, p - glm::dvec3(s, 0, 0), p + glm::dvec3(s, 0, 0), colour);
    addLine(out, p - glm::dvec3(0, s, 0), p + glm::dvec3(0, s, 0), colour);
    addLine(out, p - glm::dvec3(0, 0, s), p + glm::dvec3(0, 0, s), colour);
}

}  // namespace

std::vector<MotionPath> motionPaths(const Scene& scene, const PoseSource& poses, const std::vector<int>& nodes, double end, double fps,
                                    const Document& doc, int clip, const std::vector<Finding>& findings)
{
    std::vector<MotionPath> paths;
    for (int n : nodes)
        if (n >= 0 && static_cast<std::size_t>(n) < scene.nodes.size()) paths.push_back(MotionPath{n, {}, {}});
    if (paths.empty() || !(end > 0) || !(fps > 0)) return paths;
    const double step = std::max(1.0 / fps, end / 2000.0);
    const auto frames = static_cast<std::size_t>(std::floor(end / step + 1e-9));
    for (std::size_t k = 0; k <= frames; ++k) {
        const std::vector<glm::dmat4> world = worldMatrices(scene, poses.at(std::min(end, static_cast<double>(k) * step)));
        for (MotionPath& p : paths) p.points.push_back(glm::dvec3(world[static_cast<std::size_t>(p.node)][3]));
    }
    if (clip < 0 || static_cast<std::size_t>(clip) >= doc.clips.size()) return paths;
    const Clip& c = *doc.clips[static_cast<std::size_t>(clip)];
    for (const Finding& f : findings) {
        if (f.track.clip != static_cast<std::size_t>(clip) || f.track.track >= c.tracks.size()) continue;
        const int node = scene.indexOf(c.tracks[f.track.track]->node);
        for (MotionPath& p : paths) {
            if (p.node != node) continue;
            for (double t : f.times) p.findings.push_back(glm::dvec3(worldMatrices(scene, poses.at(t))[static_cast<std::size_t>(node)][3]));
        }
    }
    return paths;
}

void addMotionPath(std::vector<LineVertex>& out, const MotionPath& path, double size)
{
    for (std::size_t k = 0; k + 1 < path.points.size(); ++k) addLine(out, path.points[k], path.points[k + 1], kPathColour);
    for (const glm::dvec3& p : path.points) cross(out, p, size, kPathColour * 0.8f);
    for (const glm::dvec3& p : path.findings) cross(out, p, size * 4, kFindingColour);
}

}  // namespace kinema::editor
