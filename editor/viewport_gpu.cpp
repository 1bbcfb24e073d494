#include "editor/viewport_gpu.h"

#include <QImage>

namespace kinema::editor {

namespace {

GLuint arrayBuffer(QOpenGLFunctions_3_3_Core& gl, GLuint location, int size, const std::vector<float>& data, GLenum usage)
{
    GLuint b = 0;
    gl.glGenBuffers(1, &b);
    gl.glBindBuffer(GL_ARRAY_BUFFER, b);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), usage);
    gl.glEnableVertexAttribArray(location);
    gl.glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0, nullptr);
    return b;
}

GLuint texture(QOpenGLFunctions_3_3_Core& gl, const RenderImage& image)
{
    QImage decoded;
    if (image.bytes.empty() ||
        !decoded.loadFromData(reinterpret_cast<const uchar*>(image.bytes.data()), static_cast<int>(image.bytes.size())))
        return 0;
    // glTF's UV origin is the image's top-left, GL's texture origin its first row: no flip.
    decoded = decoded.convertToFormat(QImage::Format_RGBA8888);
    GLuint t = 0;
    gl.glGenTextures(1, &t);
    gl.glBindTexture(GL_TEXTURE_2D, t);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, decoded.width(), decoded.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, decoded.constBits());
    gl.glGenerateMipmap(GL_TEXTURE_2D);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

}  // namespace

void GpuAsset::upload(QOpenGLFunctions_3_3_Core& gl, const RenderAsset& asset)
{
    release(gl);
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        meshFirst_.push_back(primitives_.size());
        for (std::size_t k = 0; k < asset.meshes[m].primitives.size(); ++k) {
            const RenderPrimitive& rp = asset.meshes[m].primitives[k];
            GpuPrimitive p;
            p.mesh = m;
            p.primitive = k;
            p.skinned = !rp.joints.empty();
            p.morphs = !rp.morphPositions.empty();
            const GLenum usage = p.morphs ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
            gl.glGenVertexArrays(1, &p.vao);
            gl.glBindVertexArray(p.vao);
            p.buffers[0] = arrayBuffer(gl, 0, 3, rp.positions, usage);
            p.buffers[1] = arrayBuffer(gl, 1, 3, rp.normals, usage);
            if (!rp.uvs.empty()) p.buffers[2] = arrayBuffer(gl, 2, 2, rp.uvs, GL_STATIC_DRAW);
            // No uvs: the attribute stays disabled and reads as (0, 0, 0, 1).
            if (p.skinned) {
                p.buffers[3] = arrayBuffer(gl, 3, 4, rp.joints, GL_STATIC_DRAW);
                p.buffers[4] = arrayBuffer(gl, 4, 4, rp.weights, GL_STATIC_DRAW);
            }
            gl.glGenBuffers(1, &p.ebo);
            gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ebo);
            gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(rp.indices.size() * sizeof(std::uint32_t)), rp.indices.data(),
                            GL_STATIC_DRAW);
            p.indexCount = static_cast<GLsizei>(rp.indices.size());
            gl.glBindVertexArray(0);
            primitives_.push_back(p);
        }
    }
    meshFirst_.push_back(primitives_.size());
    for (const RenderImage& image : asset.images) images_.push_back(texture(gl, image));
    joints_.assign(asset.skins.size(), 0);
    for (std::size_t s = 0; s < asset.skins.size(); ++s) {
        gl.glGenTextures(1, &joints_[s]);
        gl.glBindTexture(GL_TEXTURE_2D, joints_[s]);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl.glBindTexture(GL_TEXTURE_2D, 0);
}

void GpuAsset::release(QOpenGLFunctions_3_3_Core& gl)
{
    for (GpuPrimitive& p : primitives_) {
        gl.glDeleteVertexArrays(1, &p.vao);
        gl.glDeleteBuffers(5, p.buffers);
        gl.glDeleteBuffers(1, &p.ebo);
    }
    primitives_.clear();
    meshFirst_.clear();
    for (GLuint t : images_)
        if (t) gl.glDeleteTextures(1, &t);
    images_.clear();
    if (!joints_.empty()) gl.glDeleteTextures(static_cast<GLsizei>(joints_.size()), joints_.data());
    joints_.clear();
}

void GpuAsset::updateMorph(QOpenGLFunctions_3_3_Core& gl, GpuPrimitive& p, const std::vector<float>& positions, const std::vector<float>& normals)
{
    gl.glBindBuffer(GL_ARRAY_BUFFER, p.buffers[0]);
    gl.glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data());
    gl.glBindBuffer(GL_ARRAY_BUFFER, p.buffers[1]);
    gl.glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(normals.size() * sizeof(float)), normals.data());
    gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuAsset::updateJoints(QOpenGLFunctions_3_3_Core& gl, std::size_t s, const std::vector<glm::mat4>& joints)
{
    if (s >= joints_.size() || joints.empty()) return;
    gl.glBindTexture(GL_TEXTURE_2D, joints_[s]);
    // glm is column-major: joint k's four columns are row k's four RGBA texels.
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 4, static_cast<GLsizei>(joints.size()), 0, GL_RGBA, GL_FLOAT, &joints[0][0][0]);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
}

std::pair<std::size_t, std::size_t> GpuAsset::meshRange(std::size_t m) const
{
    if (m + 1 >= meshFirst_.size()) return {0, 0};
    return {meshFirst_[m], meshFirst_[m + 1]};
}

GLuint GpuAsset::image(int index) const
{
    return index >= 0 && static_cast<std::size_t>(index) < images_.size() ? images_[static_cast<std::size_t>(index)] : 0;
}

}  // namespace kinema::editor
