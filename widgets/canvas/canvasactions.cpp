#include "canvas/canvasactions.h"

#include "actions.h"

#include "canvas/referenceimage.h"
#include "canvas/sketchcanvas.h"
#include "document.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageReader>
#include <QInputDialog>
#include <QMessageBox>

namespace linea {

namespace {

/** Relative to the project's folder when the project has a file (like `character`), else absolute. */
std::string storedPath(const QString &file, const Document &document)
{
    if (document.filePath().isEmpty())
        return QFileInfo(file).absoluteFilePath().toStdString();
    return QFileInfo(document.filePath()).absoluteDir().relativeFilePath(file).toStdString();
}

void showRefusal(QWidget *parent, const QString &message)
{
    if (!message.isEmpty())
        QMessageBox::warning(parent, QCoreApplication::translate("CanvasActions", "Reference Image"),
                             message);
}

void loadReference(Document *document, SketchCanvas *canvas, QWidget *parent, bool thisFrameOnly)
{
    QStringList patterns;
    for (const QByteArray &format : QImageReader::supportedImageFormats())
        patterns << QStringLiteral("*.") + QString::fromLatin1(format);
    const QString file = QFileDialog::getOpenFileName(
        parent, QCoreApplication::translate("CanvasActions", "Load Reference Image"), QString(),
        QCoreApplication::translate("CanvasActions", "Images (%1)").arg(patterns.join(QLatin1Char(' '))));
    if (file.isEmpty())
        return;
    if (QImageReader(file).size().isEmpty()) {
        QMessageBox::warning(
            parent, QCoreApplication::translate("CanvasActions", "Load Reference Image"),
            QCoreApplication::translate("CanvasActions", "%1 is not an image Linea can read.").arg(file));
        return;
    }
    ReferenceImage image{storedPath(file, *document), 0.5, std::nullopt};
    if (thisFrameOnly)
        image.frame = document->currentFrame();
    const QString refused = document->setReferenceImage(image);
    showRefusal(parent, refused);
    // The image belongs to the shot camera, the only view that shows it: go there to see it.
    if (refused.isEmpty())
        canvas->cameraController().toShotCamera();
}

void askOpacity(Document *document, QWidget *parent)
{
    const ReferenceImage *shown = referenceImageFor(document->project(), document->currentFrame());
    if (!shown) {
        QMessageBox::information(
            parent, QCoreApplication::translate("CanvasActions", "Reference Image Opacity"),
            QCoreApplication::translate("CanvasActions", "This frame shows no reference image."));
        return;
    }
    bool ok = false;
    const int percent =
        QInputDialog::getInt(parent, QCoreApplication::translate("CanvasActions", "Reference Image Opacity"),
                             QCoreApplication::translate("CanvasActions", "Opacity (%):"),
                             int(shown->opacity * 100 + 0.5), 0, 100, 5, &ok);
    if (!ok)
        return;
    ReferenceImage image = *shown;
    image.opacity = percent / 100.0;
    showRefusal(parent, document->setReferenceImage(image));
}

void removeReference(Document *document)
{
    if (const ReferenceImage *shown = referenceImageFor(document->project(), document->currentFrame()))
        document->removeReferenceImage(shown->frame);
}

} // namespace

void connectCanvasActions(const Actions &actions, SketchCanvas *canvas, Document *document, QWidget *parent)
{
    actions.showLineOfAction()->setChecked(canvas->showsLineOfAction());
    QObject::connect(actions.showLineOfAction(), &QAction::toggled, canvas,
                     &SketchCanvas::setShowLineOfAction);
    actions.showStrokeHistory()->setChecked(canvas->showsStrokeHistory());
    QObject::connect(actions.showStrokeHistory(), &QAction::toggled, canvas,
                     &SketchCanvas::setShowStrokeHistory);
    actions.onionSkin()->setChecked(canvas->onionSkin().enabled);
    QObject::connect(actions.onionSkin(), &QAction::toggled, canvas, &SketchCanvas::setOnionSkinEnabled);
    QObject::connect(actions.loadReferenceImage(), &QAction::triggered, parent,
                     [=] { loadReference(document, canvas, parent, false); });
    QObject::connect(actions.loadFrameReferenceImage(), &QAction::triggered, parent,
                     [=] { loadReference(document, canvas, parent, true); });
    QObject::connect(actions.referenceImageOpacity(), &QAction::triggered, parent,
                     [=] { askOpacity(document, parent); });
    QObject::connect(actions.removeReferenceImage(), &QAction::triggered, parent,
                     [=] { removeReference(document); });
}

} // namespace linea
