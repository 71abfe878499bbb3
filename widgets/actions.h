#pragma once
// Every menu and toolbar action of the application, created and named in one place.

#include "orbitcamera.h"

#include <QObject>

#include <utility>
#include <vector>

class QAction;

namespace linea {

/** The application's QActions with their texts and shortcuts; windows only wire and place them. */
class Actions : public QObject
{
    Q_OBJECT

public:
    explicit Actions(QObject *parent = nullptr);

    QAction *quit() const { return mQuit; }
    QAction *frameCharacter() const { return mFrameCharacter; }
    /** The view presets in menu order, each with its preset. */
    const std::vector<std::pair<ViewPreset, QAction *>> &viewPresets() const { return mViewPresets; }

private:
    QAction *makeAction(const QString &text, const QKeySequence &shortcut);

    QAction *mQuit;
    QAction *mFrameCharacter;
    std::vector<std::pair<ViewPreset, QAction *>> mViewPresets;
};

} // namespace linea
