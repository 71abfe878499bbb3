#pragma once
// The canvas's GL passes and their caches: the backdrop (sky, grid, contact shadow), the character
// and its onion-skin ghosts, the reference image, antialiasing and the overlay. It draws what it
// is given; it holds no document data and makes no decisions about input or the camera.

#include "canvas/frametimes.h"
#include "gl/antialiasing.h"
#include "gl/backdroprenderer.h"
#include "gl/imagerenderer.h"
#include "gl/meshrenderer.h"
#include "gl/overlayrenderer.h"
#include "view/onionskin.h"

#include <QOpenGLExtraFunctions>
#include <QRect>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <span>
#include <vector>

namespace linea {

/** The view one frame is drawn from. */
struct CanvasView {
    Camera camera;
    Viewport viewport;            ///< logical pixels, the space of strokes and projectToPixels
    double pixelRatio = 1;        ///< framebuffer pixels per logical pixel
    double unit = 1;              ///< sceneUnit() of the character
    bool still = true;            ///< nothing moved lately: software GL antialiases this frame
    std::span<const Vec3> joints; ///< the shown pose's joints (FXAA covers their bones)
    std::span<const int> parents;
    /// Where the reference image is fitted (widget pixels, canvas/referenceimage.h referenceFrame);
    /// empty: this view shows none.
    QRectF referenceFrame;
};

class CanvasRenderer : protected QOpenGLExtraFunctions
{
public:
    /** With the context current. False when a shader did not build (the canvas then stays empty). */
    bool initialize();
    /** With the context current; idempotent. */
    void release();
    bool isReady() const { return mReady; }
    AaMode antialiasing() const { return mAaMode; }

    // What to draw; each takes effect on the next frame (uploads happen there).
    void setCharacter(const Character *character, float unit);
    /** The pose on screen, as skinning transforms. */
    void setSkinning(const std::vector<RigidTransform> &skinning);
    void setGhosts(std::vector<OnionGhost> ghosts);
    void setShadow(ShadowImage shadow) { mBackdrop.setShadow(std::move(shadow)); }
    void setOverlay(const std::vector<OverlayVertex> &vertices);
    /** An image file behind the character ("" for none), decoded when the path changes. */
    void setReferenceImage(const QString &path, float opacity);

    /**
     * Draws a frame into the framebuffer `target` (bound on return). Returns false when the frame
     * left its antialiasing out because the view is moving: a still frame should follow.
     */
    bool draw(GLuint target, const CanvasView &view);

    void setFrameTiming(FrameTiming timing) { mTiming = timing; }
    FrameTiming frameTiming() const { return mTiming; }
    const FrameTimes &lastFrameTimes() const { return mTimes; }

private:
    RenderFrame renderFrame(const CanvasView &view) const;
    void upload();
    void updateGrid(const CanvasView &view);
    void drawCharacterPasses(const RenderFrame &frame, const CanvasView &view, bool multisampled);
    std::vector<QRect> characterTiles(const RenderFrame &frame, const CanvasView &view) const;
    void decodeReferenceImage();

    bool mReady = false;
    AaMode mAaMode = AaMode::None;
    BackdropRenderer mBackdrop;
    MeshRenderer mMesh;
    OverlayRenderer mOverlay;
    ImageRenderer mImage;
    FxaaPass mFxaa;
    MsaaTarget mMsaa;

    const Character *mCharacter = nullptr;
    float mUnit = 1;
    bool mMeshDirty = true, mSkinningDirty = true, mOverlayDirty = true, mImageDirty = true;
    std::vector<RigidTransform> mSkinning;
    std::vector<OnionGhost> mGhosts;
    std::vector<OverlayVertex> mOverlayVertices;
    QString mImagePath;
    float mImageOpacity = 0;
    QSizeF mImageSize;

    // The floor grid is rebuilt only when the camera, the viewport or the unit changed.
    Camera mGridCamera;
    Viewport mGridViewport;
    double mGridUnit = 0;
    bool mGridValid = false;

    FrameTiming mTiming = FrameTiming::Off;
    FrameTimes mTimes;
};

} // namespace linea
