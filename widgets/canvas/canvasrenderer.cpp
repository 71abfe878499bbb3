#include "canvas/canvasrenderer.h"

#include "canvas/referenceimage.h"
#include "canvas/screentiles.h"
#include "view/floorgrid.h"

#include <QImageReader>

#include <chrono>
#include <cmath>

namespace linea {

namespace {
double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

bool CanvasRenderer::initialize()
{
    initializeOpenGLFunctions();
    const bool ok = mBackdrop.initialize(this) && mMesh.initialize(this) && mOverlay.initialize(this) &&
                    mImage.initialize(this) && mFxaa.initialize(this);
    mMsaa.initialize(this);
    mAaMode = chooseAaMode(reinterpret_cast<const char *>(glGetString(GL_RENDERER)));
    mGridValid = false;
    mMeshDirty = mSkinningDirty = mOverlayDirty = mImageDirty = true;
    mReady = true;
    return ok;
}

void CanvasRenderer::release()
{
    if (!mReady)
        return;
    mBackdrop.release();
    mMesh.release();
    mOverlay.release();
    mImage.release();
    mFxaa.release();
    mMsaa.release();
    mReady = false;
}

void CanvasRenderer::setCharacter(const Character *character, float unit)
{
    mCharacter = character;
    mUnit = unit;
    mMeshDirty = true;
}

void CanvasRenderer::setSkinning(const std::vector<RigidTransform> &skinning)
{
    mSkinning = skinning;
    mSkinningDirty = true;
}

void CanvasRenderer::setGhosts(std::vector<OnionGhost> ghosts)
{
    mGhosts = std::move(ghosts);
    mSkinningDirty = true;
}

void CanvasRenderer::setOverlay(const std::vector<OverlayVertex> &vertices)
{
    mOverlayVertices = vertices;
    mOverlayDirty = true;
}

void CanvasRenderer::setReferenceImage(const QString &path, float opacity)
{
    mImageOpacity = opacity;
    if (path == mImagePath)
        return;
    mImagePath = path;
    mImageDirty = true;
}

void CanvasRenderer::decodeReferenceImage()
{
    QImage image;
    if (!mImagePath.isEmpty()) {
        QImageReader reader(mImagePath);
        reader.setAutoTransform(true);
        image = reader.read();
        if (image.isNull())
            qWarning("linea: the reference image %s could not be read", qPrintable(mImagePath));
    }
    mImageSize = image.size();
    mImage.setImage(image);
    mImageDirty = false;
}

void CanvasRenderer::upload()
{
    if (mMeshDirty && mCharacter)
        mMesh.setCharacter(*mCharacter, mUnit);
    if (mSkinningDirty || !mGhosts.empty()) // a ghost's draw left its skinning in the mesh
        mMesh.setSkinning(mSkinning);
    if (mImageDirty)
        decodeReferenceImage();
    if (mOverlayDirty)
        mOverlay.setVertices(mOverlayVertices);
    mMeshDirty = mSkinningDirty = mOverlayDirty = false;
}

RenderFrame CanvasRenderer::renderFrame(const CanvasView &view) const
{
    const Camera &cam = view.camera;
    const double distance = (cam.eye - cam.target).norm();
    const double zNear = std::max(0.02 * view.unit, distance * 0.01);
    const double zFar = distance + 40.0 * view.unit;
    const Mat4 viewProjection = projectionMatrix(cam, view.viewport, zNear, zFar) * viewMatrix(cam);
    const ViewFrame fr = viewFrame(cam);
    const Vec3 back(-fr.forward.x(), 0.0, -fr.forward.z());

    RenderFrame frame;
    frame.viewProjection = viewProjection.cast<float>();
    frame.eye = cam.eye.cast<float>();
    frame.target = cam.target.cast<float>();
    // Lights ride with the camera so every view reads well: key from upper left, fill from right.
    frame.keyDir = (-0.55 * fr.right + 0.9 * Vec3::UnitY() + 0.6 * back).normalized().cast<float>();
    frame.fillDir = (0.8 * fr.right + 0.2 * Vec3::UnitY() + 0.3 * back).normalized().cast<float>();
    frame.unit = static_cast<float>(view.unit);
    frame.width = static_cast<float>(view.viewport.width);
    frame.height = static_cast<float>(view.viewport.height);
    frame.fbWidth = static_cast<int>(std::lround(view.viewport.width * view.pixelRatio));
    frame.fbHeight = static_cast<int>(std::lround(view.viewport.height * view.pixelRatio));
    return frame;
}

std::vector<QRect> CanvasRenderer::characterTiles(const RenderFrame &frame, const CanvasView &view) const
{
    // Each bone's screen box, padded by the body's thickness at its distance (a tight bound is
    // not needed: FXAA leaves flat pixels as they are, the boxes only limit its cost), then the
    // 16-pixel tiles they touch: spread limbs leave most of their bounding box out.
    const Camera &cam = view.camera;
    const Vec3 forward = viewFrame(cam).forward;
    const double focal = view.viewport.height / (2.0 * std::tan(cam.fovDeg * M_PI / 360.0));
    const double s = view.pixelRatio;
    const std::span<const Vec3> joints = view.joints;
    std::vector<Vec2> screen(joints.size());
    std::vector<double> pads(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        const double depth = std::max((joints[j] - cam.eye).dot(forward), 1e-6);
        pads[j] = 0.16 * frame.unit * focal / depth + 3.0;
        screen[j] = projectToPixels(cam, view.viewport, joints[j]);
    }
    std::vector<QRect> boxes;
    for (size_t j = 0; j < joints.size(); ++j) {
        const size_t p = j < view.parents.size() && view.parents[j] >= 0 ? size_t(view.parents[j]) : j;
        const double pad = std::max(pads[j], pads[p]);
        const Vec2 lo = screen[j].cwiseMin(screen[p]).array() - pad,
                   hi = screen[j].cwiseMax(screen[p]).array() + pad;
        boxes.push_back(QRect(
            QPoint(static_cast<int>(lo.x() * s), static_cast<int>(frame.fbHeight - hi.y() * s)),
            QPoint(static_cast<int>(hi.x() * s) + 1, static_cast<int>(frame.fbHeight - lo.y() * s) + 1)));
    }
    return tileRuns(boxes, QRect(0, 0, frame.fbWidth, frame.fbHeight), 16);
}

void CanvasRenderer::updateGrid(const CanvasView &view)
{
    const Camera &cam = view.camera;
    const Viewport &vp = view.viewport;
    if (mGridValid && cam.eye == mGridCamera.eye && cam.target == mGridCamera.target &&
        cam.up == mGridCamera.up && cam.fovDeg == mGridCamera.fovDeg && vp.width == mGridViewport.width &&
        vp.height == mGridViewport.height && view.unit == mGridUnit)
        return;
    FloorGridStyle style;
    style.unit = view.unit;
    style.centre = Vec2(cam.target.x(), cam.target.z());
    mBackdrop.setGrid(floorGridVertices(cam, vp, style));
    mGridCamera = cam;
    mGridViewport = vp;
    mGridUnit = view.unit;
    mGridValid = true;
}

void CanvasRenderer::drawCharacterPasses(const RenderFrame &frame, const CanvasView &view, bool multisampled)
{
    auto clock = std::chrono::steady_clock::now();
    const auto lap = [&](double &slot) {
        if (mTiming != FrameTiming::Passes)
            return;
        glFinish();
        slot = msSince(clock);
        clock = std::chrono::steady_clock::now();
    };
    glViewport(0, 0, frame.fbWidth, frame.fbHeight);
    glClearDepthf(1.0f);
    // Only depth: the backdrop covers every pixel, drawn first; the character is depth tested.
    glClear(GL_DEPTH_BUFFER_BIT);
    updateGrid(view);
    mBackdrop.draw(frame, multisampled);
    if (mImage.hasImage() && !view.referenceFrame.isEmpty())
        mImage.draw(frame,
                    fitImageRect(mImageSize, view.referenceFrame.size()).translated(view.referenceFrame.topLeft()),
                    mImageOpacity);
    lap(mTimes.backdrop);
    mMesh.draw(frame);
    for (const OnionGhost &ghost : mGhosts) {
        mMesh.setSkinning(ghost.skinning);
        MeshLook look;
        look.tint = ghost.before ? Vec3f(0.25f, 0.45f, 0.95f) : Vec3f(0.95f, 0.40f, 0.25f);
        look.tintAmount = 0.6f;
        look.opacity = ghost.opacity;
        mMesh.draw(frame, look);
    }
    lap(mTimes.scene);
}

bool CanvasRenderer::draw(GLuint target, const CanvasView &view)
{
    if (!mReady)
        return true;
    upload();
    const RenderFrame frame = renderFrame(view);
    const auto start = std::chrono::steady_clock::now();
    const bool msaa = mAaMode == AaMode::Msaa && mMsaa.ensure(frame.fbWidth, frame.fbHeight);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    if (msaa)
        mMsaa.bind();
    drawCharacterPasses(frame, view, msaa);
    auto clock = std::chrono::steady_clock::now();
    // FXAA costs as much as the rest of a software frame: moving frames go without it, and
    // the still frame that follows is smoothed.
    bool complete = true;
    if (mAaMode == AaMode::Fxaa && !view.joints.empty()) {
        if (view.still)
            mFxaa.apply(characterTiles(frame, view), frame.fbWidth, frame.fbHeight);
        else
            complete = false;
    }
    if (mTiming == FrameTiming::Passes) {
        glFinish();
        mTimes.antialias = msSince(clock);
        clock = std::chrono::steady_clock::now();
    }
    mOverlay.draw(frame);
    if (msaa)
        mMsaa.resolveInto(target);
    if (mTiming != FrameTiming::Off) {
        glFinish();
        mTimes.overlay = msSince(clock);
        mTimes.total = msSince(start);
    }
    return complete;
}

} // namespace linea
