#pragma once

#include "view/overlaygeometry.h"
#include "gl/colortarget.h"
#include "gl/overlayrenderer.h"
#include "gl/renderframe.h"
#include "view/scenegeometry.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <functional>
#include <memory>
#include <vector>

namespace linea {

/**
 * The gradient sky and the floor y = 0 (the grid, fading with distance, and the character's soft
 * contact shadow), drawn first, without depth. On a single-sampled target the sky is drawn once
 * for a size and copied; sky and grid are cached once the camera stops and copied while it
 * stays; only the contact shadow, which follows the pose, is drawn every frame. (The floor had a
 * faint tint near the character too: blended over that much of the screen it cost ~2.5 ms a
 * frame on llvmpipe while the camera turned, for a 10 % shade the grid and shadow already give.)
 */
class BackdropRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** The contact shadow, uploaded as a texture on the next draw. */
    void setShadow(ShadowImage shadow);
    /** The grid for the current camera (floorGridVertices()); call it whenever the camera moves. */
    void setGrid(const std::vector<OverlayVertex> &vertices);
    /** Draws into the bound framebuffer; a multisampled one gets everything drawn, not copied. */
    void draw(const RenderFrame &frame, bool multisampled);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mSky, mShadowProgram;
    OverlayRenderer mGrid;
    GLuint mEmptyVao = 0, mShadowTexture = 0, mSkyVao = 0, mSkyBuffer = 0, mSkyIndices = 0;
    GLsizei mSkyIndexCount = 0;
    ColorTarget mCache;    ///< sky and grid while the camera is still
    ColorTarget mSkyCache; ///< the sky alone: the same for every camera, redrawn for a new size
    bool mCacheValid = false, mSkyCacheValid = false;
    bool mCameraJustMoved = true; ///< setGrid since the last draw: the camera moved
    ShadowImage mShadow;
    bool mShadowDirty = false;

    void createSkyMesh();
    void uploadShadow();
    /** Renders `layer` with `render` unless `valid` and still the frame's size; false if unusable. */
    bool renderLayer(ColorTarget &layer, bool &valid, const RenderFrame &frame, const std::function<void()> &render);
    void drawSkyMesh();
    void drawSky(const RenderFrame &frame, bool multisampled);
    void drawFloor(const RenderFrame &frame, bool multisampled);
    void drawShadow(const RenderFrame &frame);
};

} // namespace linea
