#pragma once
// dialogs/: the Preferences dialog over Settings.

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace linea {

class Settings;

/** Language, autosave interval and onion-skin defaults; writes Settings when accepted. */
class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(Settings *settings, QWidget *parent = nullptr);

    /** Writes the dialog's values to the settings (done on OK). */
    void apply();

private:
    Settings *mSettings;
    QComboBox *mLanguage;
    QSpinBox *mAutosave;
    QCheckBox *mOnionEnabled;
    QSpinBox *mOnionBefore;
    QSpinBox *mOnionAfter;
    QDoubleSpinBox *mOnionOpacity;
};

} // namespace linea
