#pragma once
// Loading Linea's and Qt's translations for the chosen language.

#include "settings.h"

#include <QLocale>

#include <memory>
#include <vector>

class QTranslator;

namespace linea {

/** The locale a language setting stands for (System: the system's locale). */
QLocale localeFor(Language language);

/**
 * Installs the translators for a locale: Linea's own from the embedded resource
 * (:/i18n/linea_<lang>.qm) and Qt's qtbase_<lang>.qm when the system has it. Removing them
 * (destroying the object) goes back to the source language, English.
 */
class Translations
{
public:
    Translations();
    ~Translations();

    /** True when Linea's translation for the locale was found (English needs none). */
    bool install(const QLocale &locale);
    void remove();

private:
    std::vector<std::unique_ptr<QTranslator>> mTranslators;
    QLocale mPreviousLocale;
    bool mInstalled = false;
};

} // namespace linea
