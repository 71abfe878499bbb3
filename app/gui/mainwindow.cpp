#include "mainwindow.h"
namespace linea {
MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent) {}
} // namespace linea
