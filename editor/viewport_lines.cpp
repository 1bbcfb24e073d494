#include "editor/viewport_lines.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace kinema::editor {

void addLine(std::vector<LineVertex>& out, const glm::dvec3& a, const glm::dvec3& b, const glm::vec3& colour)
{
    out.push_back({glm::vec3(a), colour});
    out.push_back({glm::vec3(b), colour});
}

void addGrid(std::vector<LineVertex>& out, double half, double step)
{
    const int n = static_cast<int>(std::floor(half / step));
    const glm::vec3 minor(0.30f), major(0.38f);
    for (int i = -n; i <= n; ++i) {
        const double v = i * step;
        const glm::vec3 c = i == 0 ? glm::vec3(0.75f, 0.22f, 0.22f) : (i % 10 == 0 ? major : minor);
        addLine(out, {-half, 0, v}, {half, 0, v}, c);  // along X: the X axis at z = 0
        const glm::vec3 cz = i == 0 ? glm::vec3(0.22f, 0.35f, 0.80f) : (i % 10 == 0 ? major : minor);
        addLine(out, {v, 0, -half}, {v, 0, half}, cz);
    }
}

void addAxes(std::vector<LineVertex>& out, const glm::dmat4& world, double length, bool selected)
{
    const glm::dvec3 origin(world[3]);
    const glm::vec3 colours[3] = {{0.90f, 0.25f, 0.25f}, {0.35f, 0.85f, 0.30f}, {0.30f, 0.45f, 0.95f}};
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 dir(world[a]);
        const double len = glm::length(dir);
        dir = len > 0 ? dir / len : glm::dvec3(a == 0, a == 1, a == 2);
        addLine(out, origin, origin + dir * length, selected ? kSelectedColour : colours[a]);
    }
}

}  // namespace kinema::editor
