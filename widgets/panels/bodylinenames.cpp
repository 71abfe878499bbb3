#include "bodylinenames.h"

#include <QCoreApplication>

namespace linea {

QString extremityName(Extremity extremity)
{
    switch (extremity) {
    case Extremity::Head:
        return QCoreApplication::translate("BodyLineNames", "Head");
    case Extremity::LeftHand:
        return QCoreApplication::translate("BodyLineNames", "Left hand");
    case Extremity::RightHand:
        return QCoreApplication::translate("BodyLineNames", "Right hand");
    case Extremity::LeftFoot:
        return QCoreApplication::translate("BodyLineNames", "Left foot");
    case Extremity::RightFoot:
        return QCoreApplication::translate("BodyLineNames", "Right foot");
    }
    return {};
}

QString bodyLineName(const std::string &id)
{
    // Extremity ids contain '_' but never '-', so a humanoid id splits at its only '-'.
    const size_t dash = id.find('-');
    if (dash != std::string::npos && id.find('-', dash + 1) == std::string::npos) {
        const auto first = extremityFromId(std::string_view(id).substr(0, dash));
        const auto second = extremityFromId(std::string_view(id).substr(dash + 1));
        if (first && second)
            //: A body line between two extremities, e.g. "Head – Left foot".
            return QCoreApplication::translate("BodyLineNames", "%1 – %2")
                .arg(extremityName(*first), extremityName(*second));
    }
    // Limb lines (issue 15).
    if (id == "left_arm")
        return QCoreApplication::translate("BodyLineNames", "Left arm");
    if (id == "right_arm")
        return QCoreApplication::translate("BodyLineNames", "Right arm");
    if (id == "left_leg")
        return QCoreApplication::translate("BodyLineNames", "Left leg");
    if (id == "right_leg")
        return QCoreApplication::translate("BodyLineNames", "Right leg");
    if (id == "neck")
        return QCoreApplication::translate("BodyLineNames", "Neck");
    if (id == "spine")
        return QCoreApplication::translate("BodyLineNames", "Spine");
    if (id.rfind("limb:", 0) == 0)
        //: A limb line of a rig without a humanoid map, from the named joint out to its tip.
        return QCoreApplication::translate("BodyLineNames", "Limb from %1").arg(QString::fromStdString(id.substr(5)));
    return QString::fromStdString(id);
}

} // namespace linea
