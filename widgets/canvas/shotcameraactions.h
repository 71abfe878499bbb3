#pragma once
// View > Shot Camera, Set Shot Camera, Clear Shot Camera and Play From Shot Camera (made in
// Actions), wired to the canvas's camera and the document's shot camera.

#include <QObject>
#include <QString>

namespace linea {

class Actions;
class Document;
class Settings;
class SketchCanvas;

/**
 * Setting and clearing the shot camera are document edits (one undo step each); going back to
 * it (0) and the playback option only move the view, which no undo step records. The actions
 * that need a shot camera are enabled only when the project has one.
 */
class ShotCameraActions : public QObject
{
    Q_OBJECT

public:
    ShotCameraActions(const Actions &actions, SketchCanvas *canvas, Document *document, Settings *settings,
                      QObject *parent = nullptr);

    /** Stores the view (where a glide is heading, if one is running) as the shot camera. */
    void setFromView();
    /** Glides the view to the shot camera; false when the project has none. */
    bool returnToShot();

signals:
    /** What happened, or why not: for the status bar. */
    void message(const QString &text);
    /**
     * A message that no longer holds: "This view is the shot camera" once a view preset leaves
     * it (issue 28, item 8). The status bar drops it if it still shows it.
     */
    void messageWithdrawn(const QString &text);

private:
    void updateEnabled();
    QString shotViewMessage() const;

    const Actions &mActions;
    SketchCanvas *mCanvas;
    Document *mDocument;
};

} // namespace linea
