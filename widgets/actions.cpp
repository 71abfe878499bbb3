#include "actions.h"

#include <QAction>
#include <QKeySequence>

namespace linea {

Actions::Actions(QObject *parent) : QObject(parent)
{
    mQuit = makeAction(tr("&Quit"), QKeySequence::Quit);
    mFrameCharacter = makeAction(tr("&Frame Character"), Qt::Key_F);
    mViewPresets = {
        {ViewPreset::Front, makeAction(tr("F&ront"), Qt::Key_1)},
        {ViewPreset::Side, makeAction(tr("&Side"), Qt::Key_2)},
        {ViewPreset::Back, makeAction(tr("&Back"), Qt::Key_3)},
        {ViewPreset::Top, makeAction(tr("&Top"), Qt::Key_4)},
        {ViewPreset::ThreeQuarter, makeAction(tr("Three-&Quarter"), Qt::Key_5)},
    };
}

QAction *Actions::makeAction(const QString &text, const QKeySequence &shortcut)
{
    auto *action = new QAction(text, this);
    action->setShortcut(shortcut);
    return action;
}

} // namespace linea
