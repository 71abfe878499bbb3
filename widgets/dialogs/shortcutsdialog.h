#pragma once
// dialogs/: Help > Keyboard Shortcuts, a searchable list of the application's actions.

#include <QDialog>
#include <QList>

class QAction;
class QLineEdit;
class QTreeWidget;

namespace linea {

/**
 * Lists every action that has a shortcut (text, keys, the menu it is in), then the canvas's and
 * the timeline's mouse gestures. Typing in the search field keeps the rows whose action, keys or
 * menu contain the words typed. Built from the actions at open time, so it never disagrees with
 * the menus.
 */
class ShortcutsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent = nullptr);

    QLineEdit *searchField() const { return mSearch; }
    QTreeWidget *list() const { return mList; }
    /** The rows the search leaves visible, as "action\tkeys". */
    QStringList visibleRows() const;

private:
    void fill(const QList<QAction *> &actions);
    void filter(const QString &text);

    QLineEdit *mSearch;
    QTreeWidget *mList;
};

/** An action's text as a menu shows it, without the & of its accelerator. */
QString plainActionText(const QAction *action);

} // namespace linea
