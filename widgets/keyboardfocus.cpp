#include "keyboardfocus.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSpinBox>
#include <QTimer>

namespace linea {

namespace {

/** Escape: the spin box shows its value again, so losing focus does not apply what was typed. */
void revert(QWidget *field)
{
    if (auto *box = qobject_cast<QSpinBox *>(field))
        box->setValue(box->value());
    else if (auto *box = qobject_cast<QDoubleSpinBox *>(field))
        box->setValue(box->value());
}

/**
 * The keys a number field edits with: digits and signs, the editing and moving keys, Enter,
 * Escape, Tab, and Ctrl + A, C, V, X, Y, Z. Every other key (Space, letters, Ctrl+E, Alt + …)
 * cannot edit a number, so it stays the application's shortcut while the field has focus.
 */
bool numberFieldKeeps(const QKeyEvent *key)
{
    const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;
    const int k = key->key();
    if (mods & (Qt::AltModifier | Qt::MetaModifier))
        return false;
    if (mods & Qt::ControlModifier)
        return k == Qt::Key_A || k == Qt::Key_C || k == Qt::Key_V || k == Qt::Key_X || k == Qt::Key_Y ||
               k == Qt::Key_Z;
    if ((k >= Qt::Key_0 && k <= Qt::Key_9) || k == Qt::Key_Period || k == Qt::Key_Comma ||
        k == Qt::Key_Minus || k == Qt::Key_Plus)
        return true;
    switch (k) {
    case Qt::Key_Backspace:
    case Qt::Key_Delete:
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Home:
    case Qt::Key_End:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
    case Qt::Key_Return:
    case Qt::Key_Enter:
    case Qt::Key_Escape:
    case Qt::Key_Tab:
    case Qt::Key_Backtab:
        return true;
    default:
        return false;
    }
}

} // namespace

KeyboardFocus::KeyboardFocus(QWidget *window, QWidget *home) : QObject(window), mWindow(window), mHome(home)
{
    qApp->installEventFilter(this);
}

KeyboardFocus::~KeyboardFocus()
{
    qApp->removeEventFilter(this);
}

bool KeyboardFocus::isTextField(const QWidget *widget)
{
    return qobject_cast<const QAbstractSpinBox *>(widget) || qobject_cast<const QLineEdit *>(widget);
}

bool KeyboardFocus::belongsToWindow(const QWidget *widget) const
{
    // Walks across window boundaries too: a floating dock is a window of its own.
    for (const QWidget *w = widget; w; w = w->parentWidget()) {
        if (w == mWindow)
            return true;
        if (qobject_cast<const QDialog *>(w))
            return false; // a dialog's fields keep their keys
    }
    return false;
}

bool KeyboardFocus::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride) {
        // Not accepting the override lets the shortcut run instead of the field taking the key.
        auto *widget = qobject_cast<QWidget *>(watched);
        if (qobject_cast<QAbstractSpinBox *>(widget) && belongsToWindow(widget) &&
            !numberFieldKeeps(static_cast<QKeyEvent *>(event)))
            return true;
    } else if (event->type() == QEvent::KeyPress) {
        auto *widget = qobject_cast<QWidget *>(watched);
        const int key = static_cast<QKeyEvent *>(event)->key();
        const bool done = key == Qt::Key_Return || key == Qt::Key_Enter || key == Qt::Key_Escape;
        // A spin box forwards its keys to its inner line edit: act once, on the spin box.
        if (done && widget && widget->hasFocus() && isTextField(widget) &&
            !qobject_cast<QAbstractSpinBox *>(widget->parentWidget()) && belongsToWindow(widget)) {
            if (key == Qt::Key_Escape)
                revert(widget);
            // Enter is applied by the field itself, before the queued call moves the focus.
            QTimer::singleShot(0, this, &KeyboardFocus::returnFromField);
        }
    } else if (event->type() == QEvent::Hide) {
        auto *dialog = qobject_cast<QDialog *>(watched);
        if (dialog && dialog->isWindow())
            QTimer::singleShot(0, this, &KeyboardFocus::returnAfterDialog);
    }
    return QObject::eventFilter(watched, event);
}

void KeyboardFocus::returnFromField()
{
    if (mHome)
        mHome->setFocus(Qt::OtherFocusReason);
}

void KeyboardFocus::returnAfterDialog()
{
    if (!mWindow || !mHome || QApplication::activeModalWidget())
        return; // another dialog is still open (a file dialog over the export dialog)
    QWidget *focus = mWindow->focusWidget();
    if (!focus || isTextField(focus))
        mHome->setFocus(Qt::OtherFocusReason);
}

} // namespace linea
