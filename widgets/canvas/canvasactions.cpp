#include "canvas/canvasactions.h"

#include "canvas/referenceimage.h"
#include "commands/setreferenceimagecommand.h"
#include "document.h"
#include "sketchcanvas.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageReader>
#include <QInputDialog>
#include <QMenu>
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

void loadReference(Document *document, QWidget *parent, bool thisFrameOnly)
{
    QStringList patterns;
    for (const QByteArray &format : QImageReader::supportedImageFormats())
        patterns << QStringLiteral("*.") + QString::fromLatin1(format);
    const QString file = QFileDialog::getOpenFileName(parent, QCoreApplication::translate("CanvasActions", "Load Reference Image"), QString(),
                                                      QCoreApplication::translate("CanvasActions", "Images (%1)").arg(patterns.join(QLatin1Char(' '))));
    if (file.isEmpty())
        return;
    if (QImageReader(file).size().isEmpty()) {
        QMessageBox::warning(parent, QCoreApplication::translate("CanvasActions", "Load Reference Image"), QCoreApplication::translate("CanvasActions", "%1 is not an image Linea can read.").arg(file));
        return;
    }
    ReferenceImage image{storedPath(file, *document), 0.5, std::nullopt};
    if (thisFrameOnly)
        image.frame = document->currentFrame();
    document->pushEdit(new SetReferenceImageCommand(document, image));
}

void askOpacity(Document *document, QWidget *parent)
{
    const ReferenceImage *shown = referenceImageFor(document->project(), document->currentFrame());
    if (!shown) {
        QMessageBox::information(parent, QCoreApplication::translate("CanvasActions", "Reference Image Opacity"), QCoreApplication::translate("CanvasActions", "This frame shows no reference image."));
        return;
    }
    bool ok = false;
    const int percent = QInputDialog::getInt(parent, QCoreApplication::translate("CanvasActions", "Reference Image Opacity"), QCoreApplication::translate("CanvasActions", "Opacity (%):"),
                                             int(shown->opacity * 100 + 0.5), 0, 100, 5, &ok);
    if (!ok)
        return;
    ReferenceImage image = *shown;
    image.opacity = percent / 100.0;
    document->pushEdit(new SetReferenceImageCommand(document, image));
}

void removeReference(Document *document)
{
    if (const ReferenceImage *shown = referenceImageFor(document->project(), document->currentFrame()))
        document->pushEdit(SetReferenceImageCommand::clear(document, shown->frame));
}

QAction *toggle(QMenu *menu, const QString &text, bool on, QWidget *parent)
{
    QAction *action = new QAction(text, parent);
    action->setCheckable(true);
    action->setChecked(on);
    menu->addAction(action);
    return action;
}

} // namespace

void addCanvasActions(QMenu *menu, SketchCanvas *canvas, Document *document, QWidget *parent)
{
    menu->addSeparator();
    QAction *loa = toggle(menu, QCoreApplication::translate("CanvasActions", "Show &Line of Action"), canvas->showsLineOfAction(), parent);
    QObject::connect(loa, &QAction::toggled, canvas, &SketchCanvas::setShowLineOfAction);
    QAction *history = toggle(menu, QCoreApplication::translate("CanvasActions", "Show Stroke &History"), canvas->showsStrokeHistory(), parent);
    QObject::connect(history, &QAction::toggled, canvas, &SketchCanvas::setShowStrokeHistory);
    QAction *onion = toggle(menu, QCoreApplication::translate("CanvasActions", "&Onion Skin"), canvas->onionSkin().enabled, parent);
    QObject::connect(onion, &QAction::toggled, canvas, &SketchCanvas::setOnionSkinEnabled);
    menu->addSeparator();
    QAction *load = menu->addAction(QCoreApplication::translate("CanvasActions", "Load &Reference Image…"));
    QObject::connect(load, &QAction::triggered, parent, [=] { loadReference(document, parent, false); });
    QAction *loadFrame = menu->addAction(QCoreApplication::translate("CanvasActions", "Load Reference Image for This &Frame…"));
    QObject::connect(loadFrame, &QAction::triggered, parent, [=] { loadReference(document, parent, true); });
    QAction *opacity = menu->addAction(QCoreApplication::translate("CanvasActions", "Reference Image &Opacity…"));
    QObject::connect(opacity, &QAction::triggered, parent, [=] { askOpacity(document, parent); });
    QAction *remove = menu->addAction(QCoreApplication::translate("CanvasActions", "Remove Reference Image"));
    QObject::connect(remove, &QAction::triggered, parent, [=] { removeReference(document); });
}

} // namespace linea
