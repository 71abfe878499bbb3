#include "mainwindow.h"
#include <QApplication>
int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    linea::MainWindow w;
    w.show();
    return app.exec();
}
