#include "dialogs/shortcutsdialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QMenu>
#include <QToolBar>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

#include <algorithm>

namespace linea {

namespace {

/** Where the user finds the action: its menu's title (a submenu's own), else "Toolbar". */
QString placeOf(const QAction *action)
{
    QString place;
    for (QObject *object : action->associatedObjects()) {
        if (auto *menu = qobject_cast<QMenu *>(object); menu && !menu->title().isEmpty())
            return QString(menu->title()).remove(QLatin1Char('&'));
        if (qobject_cast<QToolBar *>(object))
            place = ShortcutsDialog::tr("Toolbar");
    }
    return place.isEmpty() ? ShortcutsDialog::tr("Window") : place;
}

struct Gesture {
    const char *what;
    const char *how;
};

// The canvas's and the timeline's mouse gestures: they are no actions, the user still needs them.
const Gesture kGestures[] = {
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Draw a line of action"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Left drag")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Draw a secondary line"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Shift + left drag")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Pin or unpin a joint"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Ctrl + click on the joint")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Orbit the camera"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Right drag, or Alt + left drag")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Pan the camera"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Middle drag")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Zoom the camera"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Wheel")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Zoom the timeline"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Ctrl + wheel over the timeline")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Scroll the timeline"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Wheel over the timeline")},
    {QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Retime keys"),
     QT_TRANSLATE_NOOP("linea::ShortcutsDialog", "Drag keys in the timeline")},
};

} // namespace

QString plainActionText(const QAction *action)
{
    QString text = action->text();
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QLatin1Char('\x01'), QLatin1Char('&'));
    return text;
}

ShortcutsDialog::ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent)
    : QDialog(parent), mSearch(new QLineEdit(this)), mList(new QTreeWidget(this))
{
    setWindowTitle(tr("Keyboard Shortcuts"));
    mSearch->setPlaceholderText(tr("Search actions, keys or menus"));
    mSearch->setClearButtonEnabled(true);
    mList->setColumnCount(3);
    mList->setHeaderLabels({tr("Action"), tr("Keys"), tr("Menu")});
    mList->setRootIsDecorated(false);
    mList->setAlternatingRowColors(true);
    mList->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mSearch);
    layout->addWidget(mList, 1);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mSearch, &QLineEdit::textChanged, this, &ShortcutsDialog::filter);
    fill(actions);
    // Wide enough for every column's longest entry (the Menu column was cut off at 620 px; issue
    // 28, item 17), within the screen.
    int columns = 0;
    for (int c = 0; c < mList->columnCount(); ++c) {
        mList->resizeColumnToContents(c);
        columns += std::max(mList->columnWidth(c), mList->header()->sectionSizeHint(c));
    }
    const QMargins margins = layout->contentsMargins();
    const int needed = columns + mList->verticalScrollBar()->sizeHint().width() + 2 * mList->frameWidth() +
                       margins.left() + margins.right() + 8;
    const QScreen *screen = parent ? parent->screen() : QGuiApplication::primaryScreen();
    const int available = screen ? screen->availableGeometry().width() - 40 : needed;
    resize(std::clamp(needed, 620, std::max(620, available)), 560);
}

void ShortcutsDialog::fill(const QList<QAction *> &actions)
{
    QList<QTreeWidgetItem *> rows;
    for (const QAction *action : actions) {
        if (action->shortcuts().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence &keySequence : action->shortcuts())
            keys << keySequence.toString(QKeySequence::NativeText);
        rows << new QTreeWidgetItem({plainActionText(action), keys.join(tr(", ")), placeOf(action)});
    }
    // Grouped by menu, menus in the order their first action was made (File, View, Edit, …).
    QStringList places;
    for (const QTreeWidgetItem *row : rows)
        if (!places.contains(row->text(2)))
            places << row->text(2);
    std::stable_sort(rows.begin(), rows.end(), [&](const QTreeWidgetItem *a, const QTreeWidgetItem *b) {
        return places.indexOf(a->text(2)) < places.indexOf(b->text(2));
    });
    for (const Gesture &gesture : kGestures)
        rows << new QTreeWidgetItem({tr(gesture.what), tr(gesture.how), tr("Mouse")});
    mList->addTopLevelItems(rows);
}

void ShortcutsDialog::filter(const QString &text)
{
    const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (int row = 0; row < mList->topLevelItemCount(); ++row) {
        QTreeWidgetItem *item = mList->topLevelItem(row);
        const QString haystack =
            item->text(0) + QLatin1Char(' ') + item->text(1) + QLatin1Char(' ') + item->text(2);
        bool match = true;
        for (const QString &word : words)
            match = match && haystack.contains(word, Qt::CaseInsensitive);
        item->setHidden(!match);
    }
}

QStringList ShortcutsDialog::visibleRows() const
{
    QStringList rows;
    for (int row = 0; row < mList->topLevelItemCount(); ++row)
        if (!mList->topLevelItem(row)->isHidden())
            rows << mList->topLevelItem(row)->text(0) + QLatin1Char('\t') + mList->topLevelItem(row)->text(1);
    return rows;
}

} // namespace linea
