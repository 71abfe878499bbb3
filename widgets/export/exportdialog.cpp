#include "exportdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include <cmath>

namespace linea {

ExportDialog::ExportDialog(int length, double projectFps, const QString &suggestedPath, QWidget *parent)
    : QDialog(parent), mFormat(new QComboBox(this)), mPreset(new QComboBox(this)), mUnit(new QLabel(this)),
      mPath(new QLineEdit(this)), mFirst(new QSpinBox(this)),
      mLast(new QSpinBox(this)), mFps(new QDoubleSpinBox(this)),
      mButtons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setWindowTitle(tr("Export Animation"));
    mFormat->addItem(tr("BVH motion (*.bvh)"), int(ExportFormat::Bvh));
    mFormat->addItem(tr("FBX binary 7.4 (*.fbx)"), int(ExportFormat::Fbx));
    mFormat->addItem(tr("glTF binary (*.glb)"), int(ExportFormat::Glb));
    mPreset->addItem(tr("Maya / MotionBuilder (cm)"), int(ExportPreset::MayaMotionBuilder));
    mPreset->addItem(tr("Blender (m)"), int(ExportPreset::Blender));
    mPreset->addItem(tr("Keep the rig's units"), int(ExportPreset::KeepRigUnits));
    mPreset->setToolTip(tr("The unit of the numbers in the file. Maya and MotionBuilder work in centimetres, "
                           "Blender in metres; a BVH file does not say which it uses."));
    mRig.metresPerUnit = 1; // the mannequin's, until setCharacter says otherwise
    mPath->setText(suggestedPath);
    auto *browse = new QPushButton(tr("&Browse…"), this);
    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(mPath, 1);
    fileRow->addWidget(browse);
    mFirst->setRange(0, length - 1);
    mLast->setRange(0, length - 1);
    mLast->setValue(length - 1);
    mFps->setRange(1, 1000);
    mFps->setDecimals(3);
    mFps->setValue(projectFps);
    mFps->setSuffix(tr(" fps"));
    mButtons->button(QDialogButtonBox::Ok)->setText(tr("&Export"));

    auto *form = new QFormLayout(this);
    form->addRow(tr("&Format:"), mFormat);
    form->addRow(tr("&Preset:"), mPreset);
    form->addRow(tr("Units:"), mUnit);
    auto *fileLabel = new QLabel(tr("F&ile:"), this); // the row holds a layout: name the field for Alt+I
    fileLabel->setBuddy(mPath);
    form->addRow(fileLabel, fileRow);
    form->addRow(tr("F&irst frame:"), mFirst);
    form->addRow(tr("&Last frame:"), mLast);
    form->addRow(tr("Frame &rate:"), mFps);
    form->addRow(mButtons);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(mFormat, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChanged);
    connect(mPreset, &QComboBox::currentIndexChanged, this, [this] {
        mPresets[size_t(mFormat->currentData().toInt())] = preset();
        updateUnits();
    });
    connect(mPath, &QLineEdit::textChanged, this, &ExportDialog::updateOk);
    connect(mFirst, &QSpinBox::valueChanged, this, &ExportDialog::updateOk);
    connect(mLast, &QSpinBox::valueChanged, this, &ExportDialog::updateOk);
    connect(mButtons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(mButtons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    formatChanged();
}

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.format = ExportFormat(mFormat->currentData().toInt());
    r.path = mPath->text().trimmed();
    r.firstFrame = mFirst->value();
    r.lastFrame = mLast->value();
    r.fps = mFps->value();
    r.units = presetUnits(preset(), mRig);
    return r;
}

void ExportDialog::setCharacter(const Character &character)
{
    mRig.spec = character.spec;
    mRig.metresPerUnit = character.metresPerUnit;
    updateUnits();
}

void ExportDialog::setPreset(ExportPreset preset)
{
    mPreset->setCurrentIndex(mPreset->findData(int(preset)));
}

ExportPreset ExportDialog::preset() const
{
    return ExportPreset(mPreset->currentData().toInt());
}

void ExportDialog::setPresetFor(ExportFormat format, ExportPreset preset)
{
    mPresets[size_t(format)] = preset;
    if (ExportFormat(mFormat->currentData().toInt()) == format)
        setPreset(preset);
}

ExportPreset ExportDialog::presetFor(ExportFormat format) const
{
    return mPresets[size_t(format)];
}

QString ExportDialog::unitText() const
{
    const ExportRequest r = request();
    const auto units = resolveUnits(mRig, r.format, r.units);
    if (!units) // the presets never ask for what cannot be written; say so if one ever does
        return QString::fromStdString(units.message());
    const double cm = units->metresPerUnit * 100;
    if (!(cm > 0)) {
        const QString file = QFileInfo(QString::fromStdString(mRig.spec)).fileName();
        return tr("1 unit = 1 unit of %1 (its file does not say which)").arg(file);
    }
    if (std::abs(cm - 1) < 1e-9)
        return tr("1 unit = 1 cm");
    if (std::abs(cm - 100) < 1e-9)
        return r.format == ExportFormat::Glb ? tr("1 unit = 1 m (glTF is always in metres)") : tr("1 unit = 1 m");
    return tr("1 unit = %1 cm").arg(cm, 0, 'g', 6);
}

void ExportDialog::updateUnits()
{
    mUnit->setText(unitText());
}

void ExportDialog::setFormat(ExportFormat format)
{
    mFormat->setCurrentIndex(mFormat->findData(int(format)));
}

void ExportDialog::setPath(const QString &path)
{
    mPath->setText(path);
}

void ExportDialog::browse()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Animation"), mPath->text(),
                                                      mFormat->currentText());
    if (!path.isEmpty())
        mPath->setText(path);
    formatChanged();
}

void ExportDialog::formatChanged()
{
    // The suffix names the format, as for linea-cli export.
    const QString text = mPath->text().trimmed();
    if (!text.isEmpty()) {
        const QFileInfo info(text);
        const QString suffix = exportSuffix(ExportFormat(mFormat->currentData().toInt()));
        const QString base = info.suffix().isEmpty() ? text : text.left(text.size() - info.suffix().size() - 1);
        mPath->setText(base + QLatin1Char('.') + suffix);
    }
    // The format's own preset: a glTF's metres are no reason to write a BVH in metres for Maya.
    mPreset->setCurrentIndex(mPreset->findData(int(mPresets[size_t(mFormat->currentData().toInt())])));
    updateUnits();
    updateOk();
}

void ExportDialog::updateOk()
{
    const bool ok = !mPath->text().trimmed().isEmpty() && mFirst->value() <= mLast->value();
    mButtons->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

} // namespace linea
