#include "canvas/shotcameraactions.h"

#include "actions.h"
#include "canvas/sketchcanvas.h"
#include "document.h"
#include "settings.h"

#include "view/shotcamera.h"

#include <QAction>

namespace linea {

ShotCameraActions::ShotCameraActions(const Actions &actions, SketchCanvas *canvas, Document *document,
                                     Settings *settings, QObject *parent)
    : QObject(parent), mActions(actions), mCanvas(canvas), mDocument(document)
{
    connect(actions.setShotCamera(), &QAction::triggered, this, &ShotCameraActions::setFromView);
    connect(actions.shotCamera(), &QAction::triggered, this, &ShotCameraActions::returnToShot);
    connect(actions.clearShotCamera(), &QAction::triggered, this, [this] {
        if (const QString refused = mDocument->setShotCamera(std::nullopt); !refused.isEmpty())
            emit message(refused);
    });
    // Play From Shot Camera is a view setting: kept in Settings, not in the project, no undo step.
    actions.playFromShotCamera()->setChecked(settings->playFromShotCamera());
    connect(actions.playFromShotCamera(), &QAction::toggled, this,
            [settings](bool on) { settings->setPlayFromShotCamera(on); });
    connect(actions.playPause(), &QAction::toggled, this, [this](bool playing) {
        if (playing && mActions.playFromShotCamera()->isChecked())
            returnToShot();
    });
    // Another view than the shot's: "this view is the shot camera" no longer describes it.
    for (const auto &entry : actions.viewPresets())
        connect(entry.second, &QAction::triggered, this, [this] { emit messageWithdrawn(shotViewMessage()); });
    connect(document, &Document::shotCameraChanged, this, &ShotCameraActions::updateEnabled);
    // A project opens in its shot camera, when it has one (this wins over the automatic framing).
    connect(document, &Document::projectReset, this, [this] {
        updateEnabled();
        mCanvas->cameraController().toShotCamera(false);
    });
    updateEnabled();
}

void ShotCameraActions::setFromView()
{
    const Camera view = mCanvas->cameraController().destination().camera();
    if (const QString refused = mDocument->setShotCamera(shotFromView(view, mCanvas->viewport()));
        !refused.isEmpty()) {
        emit message(refused);
        return;
    }
    emit message(shotViewMessage());
}

QString ShotCameraActions::shotViewMessage() const
{
    return tr("This view is the shot camera; press 0 to come back to it.");
}

bool ShotCameraActions::returnToShot()
{
    return mCanvas->cameraController().toShotCamera();
}

void ShotCameraActions::updateEnabled()
{
    const bool has = mDocument->project().shotCamera.has_value();
    mActions.shotCamera()->setEnabled(has);
    mActions.clearShotCamera()->setEnabled(has);
}

} // namespace linea
