#include "gl/backdroprenderer.h"

#include "view/floorgrid.h"
#include "gl/glprogram.h"
#include "gl/shaders.h"

#include <algorithm>
#include <cstdint>
#include <functional>

namespace linea {

namespace {

// Cells of the sky mesh: the vignette, interpolated over 16x10 cells, is within 0.1 % of the
// per-pixel curve (the grid of a 24-bit framebuffer steps by 0.4 %).
constexpr int kSkyColumns = 16, kSkyRows = 10;

struct SkyMesh {
    std::vector<float> ndc;
    std::vector<std::uint32_t> indices;
};

SkyMesh skyMesh()
{
    SkyMesh m;
    for (int j = 0; j <= kSkyRows; ++j)
        for (int i = 0; i <= kSkyColumns; ++i) {
            m.ndc.push_back(-1.0f + 2.0f * float(i) / kSkyColumns);
            m.ndc.push_back(-1.0f + 2.0f * float(j) / kSkyRows);
        }
    const auto at = [](int i, int j) { return static_cast<std::uint32_t>(j * (kSkyColumns + 1) + i); };
    for (int j = 0; j < kSkyRows; ++j)
        for (int i = 0; i < kSkyColumns; ++i)
            m.indices.insert(m.indices.end(),
                             {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

} // namespace

void BackdropRenderer::createSkyMesh()
{
    const SkyMesh mesh = skyMesh();
    mSkyIndexCount = static_cast<GLsizei>(mesh.indices.size());
    mGl->glGenVertexArrays(1, &mSkyVao);
    mGl->glGenBuffers(1, &mSkyBuffer);
    mGl->glGenBuffers(1, &mSkyIndices);
    mGl->glBindVertexArray(mSkyVao);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mSkyBuffer);
    mGl->glBufferData(GL_ARRAY_BUFFER, mesh.ndc.size() * sizeof(float), mesh.ndc.data(), GL_STATIC_DRAW);
    mGl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mSkyIndices);
    mGl->glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t), mesh.indices.data(),
                      GL_STATIC_DRAW);
    mGl->glEnableVertexAttribArray(0);
    mGl->glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    mGl->glBindVertexArray(0);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, 0);
}

bool BackdropRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mCache.initialize(gl);
    mSkyCache.initialize(gl);
    mCacheValid = mSkyCacheValid = false;
    mSky = buildProgram(shaders::kSkyVertex, shaders::kSkyFragment);
    mShadowProgram = buildProgram(shaders::kShadowVertex, shaders::kShadowFragment);
    mGl->glGenVertexArrays(1, &mEmptyVao); // core profile draws need a bound VAO, even an empty one
    createSkyMesh();
    mGl->glGenTextures(1, &mShadowTexture);
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mShadowDirty = true;
    return mSky && mShadowProgram && mGrid.initialize(gl);
}

void BackdropRenderer::release()
{
    if (mEmptyVao) {
        mGl->glDeleteVertexArrays(1, &mEmptyVao);
        mGl->glDeleteVertexArrays(1, &mSkyVao);
        mGl->glDeleteBuffers(1, &mSkyBuffer);
        mGl->glDeleteBuffers(1, &mSkyIndices);
        mGl->glDeleteTextures(1, &mShadowTexture);
        mCache.release();
        mSkyCache.release();
        mGrid.release();
    }
    mEmptyVao = mShadowTexture = mSkyVao = mSkyBuffer = mSkyIndices = 0;
    mCacheValid = mSkyCacheValid = false;
    mSky.reset();
    mShadowProgram.reset();
}

void BackdropRenderer::setShadow(ShadowImage shadow)
{
    mShadow = std::move(shadow);
    mShadowDirty = true;
}

void BackdropRenderer::setGrid(const std::vector<OverlayVertex> &vertices)
{
    mGrid.setVertices(vertices);
    mCacheValid = false;
    mCameraJustMoved = true;
}

void BackdropRenderer::uploadShadow()
{
    const int size = std::max(mShadow.size, 1);
    std::vector<unsigned char> rgba(size_t(size) * size * 4, 0);
    for (size_t i = 0; i < mShadow.darkness.size(); ++i) {
        rgba[4 * i + 0] = 18; // (0.07, 0.06, 0.06): a warm near-black
        rgba[4 * i + 1] = 15;
        rgba[4 * i + 2] = 15;
        rgba[4 * i + 3] = static_cast<unsigned char>(mShadow.darkness[i] * 0.72f + 0.5f);
    }
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    mGl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mShadowDirty = false;
}

void BackdropRenderer::drawSkyMesh()
{
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glDisable(GL_BLEND);
    mSky->bind();
    mSky->setUniformValue("uTop", 0.50f, 0.53f, 0.58f);
    mSky->setUniformValue("uBottom", 0.78f, 0.77f, 0.75f);
    mGl->glBindVertexArray(mSkyVao);
    mGl->glDrawElements(GL_TRIANGLES, mSkyIndexCount, GL_UNSIGNED_INT, nullptr);
    mGl->glBindVertexArray(0);
    mSky->release();
}

void BackdropRenderer::drawSky(const RenderFrame &frame, bool multisampled)
{
    // A copy into a multisampled target is not allowed: draw the mesh there (on a GPU).
    if (multisampled || !renderLayer(mSkyCache, mSkyCacheValid, frame, [this] { drawSkyMesh(); }))
        drawSkyMesh();
    else
        mSkyCache.copyToBound();
}

void BackdropRenderer::drawFloor(const RenderFrame &frame, bool multisampled)
{
    drawSky(frame, multisampled);
    mGrid.draw(frame); // empty from below the floor
}

void BackdropRenderer::drawShadow(const RenderFrame &frame)
{
    if (mShadow.size == 0 || frame.eye.y() <= 0)
        return;
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glEnable(GL_BLEND);
    mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    if (mShadowDirty)
        uploadShadow();
    const Vec4 &area = mShadow.area;
    mShadowProgram->bind();
    mGl->glUniformMatrix4fv(mShadowProgram->uniformLocation("uViewProjection"), 1, GL_FALSE,
                            frame.viewProjection.data());
    mShadowProgram->setUniformValue("uShadowArea", float(area.x()), float(area.y()), float(area.z()),
                                    float(area.w()));
    mShadowProgram->setUniformValue("uShadow", 0);
    mGl->glActiveTexture(GL_TEXTURE0);
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glBindVertexArray(mEmptyVao);
    mGl->glDrawArrays(GL_TRIANGLE_FAN, 0, shaders::kShadowSides + 2);
    mGl->glBindVertexArray(0);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mShadowProgram->release();
    mGl->glDisable(GL_BLEND);
}

bool BackdropRenderer::renderLayer(ColorTarget &layer, bool &valid, const RenderFrame &frame,
                                   const std::function<void()> &render)
{
    bool reallocated = false;
    if (!layer.ensure(frame.fbWidth, frame.fbHeight, &reallocated))
        return false;
    if (valid && !reallocated)
        return true;
    GLint target = 0;
    mGl->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, layer.framebuffer());
    render();
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    valid = true;
    return true;
}

void BackdropRenderer::draw(const RenderFrame &frame, bool multisampled)
{
    if (!mSky)
        return;
    // While the camera moves the cache would be redrawn every frame: draw directly then (a copy
    // into a multisampled target is not allowed either), and fill the cache once it stops.
    if (multisampled || mCameraJustMoved ||
        !renderLayer(mCache, mCacheValid, frame, [&] { drawFloor(frame, false); }))
        drawFloor(frame, multisampled);
    else
        mCache.copyToBound();
    mCameraJustMoved = false;
    drawShadow(frame);
}

} // namespace linea
