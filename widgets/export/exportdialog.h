#pragma once
// export/: the Export Animation dialog: format, file, frame range and frame rate.

#include "export/exportjob.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace linea {

/** Collects an ExportRequest; the file suffix follows the chosen format. */
class ExportDialog : public QDialog
{
    Q_OBJECT

public:
    /** Frames 0..length-1 of a project at projectFps; `folder` seeds the file name. */
    ExportDialog(int length, double projectFps, const QString &suggestedPath, QWidget *parent = nullptr);

    ExportRequest request() const;
    void setFormat(ExportFormat format);
    void setPath(const QString &path);

private:
    void browse();
    void formatChanged();
    void updateOk();

    QComboBox *mFormat;
    QLineEdit *mPath;
    QSpinBox *mFirst;
    QSpinBox *mLast;
    QDoubleSpinBox *mFps;
    QDialogButtonBox *mButtons;
};

} // namespace linea
