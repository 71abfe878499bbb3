#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace linea {

QLocale localeFor(Language language)
{
    switch (language) {
    case Language::English: return QLocale(QLocale::English, QLocale::UnitedStates);
    case Language::French: return QLocale(QLocale::French, QLocale::France);
    case Language::System: break;
    }
    return QLocale::system();
}

Translations::Translations() = default;

Translations::~Translations()
{
    remove();
}

bool Translations::install(const QLocale &locale)
{
    remove();
    mPreviousLocale = QLocale();
    mInstalled = true;
    QLocale::setDefault(locale);
    // English is the source language; its translation holds only the plural forms
    // ("Move %n keyframe(s)": "Move 1 keyframe", "Move 2 keyframes").
    const bool english = locale.language() == QLocale::English || locale.language() == QLocale::C;
    const QLocale file = english ? QLocale(QLocale::English, QLocale::UnitedStates) : locale;
    auto linea = std::make_unique<QTranslator>();
    const bool found = linea->load(file, QStringLiteral("linea"), QStringLiteral("_"), QStringLiteral(":/i18n"));
    if (found) {
        QCoreApplication::installTranslator(linea.get());
        mTranslators.push_back(std::move(linea));
    }
    if (english)
        return true;
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        mTranslators.push_back(std::move(qt));
    }
    return found;
}

void Translations::remove()
{
    for (const auto &translator : mTranslators)
        QCoreApplication::removeTranslator(translator.get());
    mTranslators.clear();
    if (mInstalled)
        QLocale::setDefault(mPreviousLocale);
    mInstalled = false;
}

} // namespace linea
