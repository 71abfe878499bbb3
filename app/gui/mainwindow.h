#pragma once
// The main window: places the canvas and the menus and wires actions to views.

#include <QMainWindow>

namespace linea {

class Actions;
class Document;
class SketchCanvas;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(Document *document, QWidget *parent = nullptr);

    SketchCanvas *canvas() const { return mCanvas; }

private:
    void createMenus();

    Document *mDocument;
    Actions *mActions;
    SketchCanvas *mCanvas;
};

} // namespace linea
