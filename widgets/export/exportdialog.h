#pragma once

#include <array>
// export/: the Export Animation dialog: format, preset (units), file, frame range and frame rate.

#include "export/exportjob.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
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

    /** The rig the export writes: its unit decides what the presets write and the unit line says. */
    void setCharacter(const Character &character);
    /** The preset of the format shown now (each format keeps its own, issue 28 item 14). */
    void setPreset(ExportPreset preset);
    ExportPreset preset() const;
    /** A format's preset, shown whenever that format is picked. BVH and FBX start on Maya's. */
    void setPresetFor(ExportFormat format, ExportPreset preset);
    ExportPreset presetFor(ExportFormat format) const;
    /** What the chosen preset makes of one unit of the file: "1 unit = 1 cm". */
    QString unitText() const;

private:
    void browse();
    void formatChanged();
    void updateUnits();
    void updateOk();

    QComboBox *mFormat;
    QComboBox *mPreset;
    QLabel *mUnit;
    QLineEdit *mPath;
    QSpinBox *mFirst;
    QSpinBox *mLast;
    QDoubleSpinBox *mFps;
    QDialogButtonBox *mButtons;
    Character mRig; ///< only its spec and metresPerUnit are set: all the presets need
    /// Per format (ExportFormat's order): what the preset box shows when that format is picked.
    std::array<ExportPreset, 3> mPresets{ExportPreset::MayaMotionBuilder, ExportPreset::MayaMotionBuilder,
                                         ExportPreset::Blender};
};

} // namespace linea
