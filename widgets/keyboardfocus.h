#pragma once
// Keeps the application's keys (Space, 1–5, F, arrows…) working: a field typed in or a dialog
// closed hands keyboard focus back to the canvas, so shortcuts a field would swallow reach the
// window's actions again.

#include <QObject>
#include <QPointer>

class QWidget;

namespace linea {

/**
 * Installed on the application (one per main window). In a spin box of `window` (a dock of it
 * too, floating or not) the keys that cannot edit a number (Space, letters, Ctrl+E…) stay the
 * application's shortcuts. Enter or Escape in a spin box or line edit of the window finishes the
 * edit — Enter applies it, Escape puts the field back to its value — and focuses `home`. When a
 * dialog closes and the window's focus would go back to such a field, it goes to `home` instead.
 */
class KeyboardFocus : public QObject
{
    Q_OBJECT

public:
    KeyboardFocus(QWidget *window, QWidget *home);
    ~KeyboardFocus() override;

    /** True for widgets that keep typed keys (spin boxes, line edits and their inner editors). */
    static bool isTextField(const QWidget *widget);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool belongsToWindow(const QWidget *widget) const;
    void returnFromField();
    void returnAfterDialog();

    QPointer<QWidget> mWindow;
    QPointer<QWidget> mHome;
};

} // namespace linea
