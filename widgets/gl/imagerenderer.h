#pragma once

#include "gl/renderframe.h"

#include <QImage>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QRectF>

#include <memory>

namespace linea {

/** The reference image: a textured rectangle in widget pixels at the far plane, behind the character. */
class ImageRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** Uploads an image (a null image clears it). */
    void setImage(const QImage &image);
    bool hasImage() const { return mHasImage; }
    void draw(const RenderFrame &frame, const QRectF &rect, float opacity);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0, mTexture = 0;
    bool mHasImage = false;
};

} // namespace linea
