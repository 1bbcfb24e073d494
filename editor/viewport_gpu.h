#pragma once
// The viewport's GL objects for one RenderAsset (io/render_asset.h): a vertex array per
// primitive (positions, normals, uvs, joints, weights, indices), a texture per image that
// decodes, and the joint matrix texture of each skin. Lives and dies with the widget's GL
// context: create, update and release it only while the context is current.
#include <QOpenGLFunctions_3_3_Core>

#include <vector>

#include "io/render_asset.h"

namespace kinema::editor {

struct GpuPrimitive {
    std::size_t mesh = 0, primitive = 0;
    GLuint vao = 0, ebo = 0;
    GLuint buffers[5] = {};  // positions, normals, uvs, joints, weights
    GLsizei indexCount = 0;
    bool skinned = false;
    bool morphs = false;
};

class GpuAsset {
public:
    void upload(QOpenGLFunctions_3_3_Core& gl, const RenderAsset& asset);
    void release(QOpenGLFunctions_3_3_Core& gl);
    // New positions and normals of a primitive with morph targets.
    void updateMorph(QOpenGLFunctions_3_3_Core& gl, GpuPrimitive& p, const std::vector<float>& positions, const std::vector<float>& normals);
    // The joint matrices of skin `s` into its texture.
    void updateJoints(QOpenGLFunctions_3_3_Core& gl, std::size_t s, const std::vector<glm::mat4>& joints);

    std::vector<GpuPrimitive>& primitives() { return primitives_; }
    // Primitives of mesh m: [first, last).
    std::pair<std::size_t, std::size_t> meshRange(std::size_t m) const;
    GLuint image(int index) const;
    GLuint jointTexture(std::size_t skin) const { return skin < joints_.size() ? joints_[skin] : 0; }

private:
    std::vector<GpuPrimitive> primitives_;
    std::vector<std::size_t> meshFirst_;  // per mesh, then the end
    std::vector<GLuint> images_;
    std::vector<GLuint> joints_;
};

}  // namespace kinema::editor
