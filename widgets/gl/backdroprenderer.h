#pragma once

#include "canvas/overlaygeometry.h"
#include "gl/colortarget.h"
#include "gl/overlayrenderer.h"
#include "gl/renderframe.h"
#include "scenegeometry.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <vector>

namespace linea {

/**
 * The gradient sky and the floor y = 0 (a tint fading with distance, the grid, the character's
 * soft contact shadow), drawn first, without depth. On a single-sampled target the part that
 * depends on the camera only (sky, tint, grid) is rendered into a cache when the camera moves
 * and copied otherwise; only the contact shadow, which follows the pose, is drawn every frame.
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
    ColorTarget mCache;
    bool mCacheValid = false;
    bool mCameraJustMoved = true; ///< setGrid since the last draw: the camera moved
    ShadowImage mShadow;
    bool mShadowDirty = false;

    void createSkyMesh();
    void uploadShadow();
    bool updateCache(const RenderFrame &frame);
    void drawSkyAndGrid(const RenderFrame &frame);
    void drawShadow(const RenderFrame &frame);
};

} // namespace linea
