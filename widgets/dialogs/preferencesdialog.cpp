#include "preferencesdialog.h"

#include "settings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

namespace linea {

PreferencesDialog::PreferencesDialog(Settings *settings, QWidget *parent)
    : QDialog(parent), mSettings(settings), mLanguage(new QComboBox(this)), mAutosave(new QSpinBox(this)),
      mOnionEnabled(new QCheckBox(tr("&Show onion skins"), this)), mOnionBefore(new QSpinBox(this)),
      mOnionAfter(new QSpinBox(this)), mOnionOpacity(new QDoubleSpinBox(this))
{
    setWindowTitle(tr("Preferences"));
    mLanguage->addItem(tr("System language"), int(Language::System));
    mLanguage->addItem(QStringLiteral("English"), int(Language::English)); // each in its own language
    mLanguage->addItem(QStringLiteral("Français"), int(Language::French));
    mLanguage->setCurrentIndex(mLanguage->findData(int(settings->language())));
    mAutosave->setRange(0, 3600);
    mAutosave->setSuffix(tr(" s"));
    mAutosave->setSpecialValueText(tr("Off"));
    mAutosave->setValue(settings->autosaveSeconds());
    mOnionEnabled->setChecked(settings->onionEnabled());
    mOnionBefore->setRange(0, 10);
    mOnionBefore->setValue(settings->onionBefore());
    mOnionAfter->setRange(0, 10);
    mOnionAfter->setValue(settings->onionAfter());
    mOnionOpacity->setRange(0.05, 1.0);
    mOnionOpacity->setSingleStep(0.05);
    mOnionOpacity->setValue(settings->onionOpacity());

    auto *general = new QFormLayout;
    general->addRow(tr("&Language:"), mLanguage);
    general->addRow(QString(), new QLabel(tr("A new language applies the next time Linea starts."), this));
    general->addRow(tr("&Autosave every:"), mAutosave);
    auto *onionBox = new QGroupBox(tr("Onion Skin"), this);
    auto *onion = new QFormLayout(onionBox);
    onion->addRow(mOnionEnabled);
    onion->addRow(tr("Keyframes &before:"), mOnionBefore);
    onion->addRow(tr("Keyframes &after:"), mOnionAfter);
    onion->addRow(tr("&Opacity:"), mOnionOpacity);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(general);
    layout->addWidget(onionBox);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        apply();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

void PreferencesDialog::apply()
{
    mSettings->setLanguage(Language(mLanguage->currentData().toInt()));
    mSettings->setAutosaveSeconds(mAutosave->value());
    mSettings->setOnionEnabled(mOnionEnabled->isChecked());
    mSettings->setOnionBefore(mOnionBefore->value());
    mSettings->setOnionAfter(mOnionAfter->value());
    mSettings->setOnionOpacity(mOnionOpacity->value());
}

} // namespace linea
