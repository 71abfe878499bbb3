#pragma once
// PLACEHOLDER main window, replaced by the GUI work in this session.
#include <QMainWindow>

namespace linea {
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
};
} // namespace linea
