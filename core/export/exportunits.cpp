#include "export/exportunits.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace linea {

const char *exportExtension(ExportFormat format)
{
    switch (format) {
    case ExportFormat::Fbx: return "fbx";
    case ExportFormat::Glb: return "glb";
    case ExportFormat::Bvh: break;
    }
    return "bvh";
}

std::optional<ExportFormat> exportFormatForPath(std::string_view path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    for (char &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (ExportFormat f : {ExportFormat::Bvh, ExportFormat::Fbx, ExportFormat::Glb})
        if (ext == std::string(".") + exportExtension(f))
            return f;
    return std::nullopt;
}

const char *unitsName(ExportUnits units)
{
    switch (units) {
    case ExportUnits::Metres: return "m";
    case ExportUnits::Centimetres: return "cm";
    case ExportUnits::Source: return "source";
    case ExportUnits::Default: break;
    }
    return "default";
}

std::optional<ExportUnits> parseUnits(std::string_view text)
{
    for (ExportUnits u : {ExportUnits::Default, ExportUnits::Metres, ExportUnits::Centimetres, ExportUnits::Source})
        if (text == unitsName(u))
            return u;
    return std::nullopt;
}

Expected<FileUnits> resolveUnits(const Character &character, ExportFormat format, ExportUnits units)
{
    const double rig = character.metresPerUnit;
    const bool known = rig > 0 && std::isfinite(rig);
    if (units == ExportUnits::Default)
        units = !known ? ExportUnits::Source : format == ExportFormat::Glb ? ExportUnits::Metres
                                                                           : ExportUnits::Centimetres;
    if (units == ExportUnits::Source)
        return FileUnits{1.0, known ? rig : 0.0};
    if (units == ExportUnits::Centimetres && format == ExportFormat::Glb)
        return makeError("glTF files are in metres by definition; export .glb in m (or the rig's own units), "
                         "or choose BVH or FBX for centimetres");
    const double target = units == ExportUnits::Metres ? 1.0 : 0.01;
    if (!known)
        return makeError(std::string("the rig's file does not say what its unit is (a BVH file never does), so "
                                     "it cannot be converted to ") +
                         (units == ExportUnits::Metres ? "metres" : "centimetres") +
                         "; export it in its own units (units: source)");
    return FileUnits{rig / target, target};
}

ExportUnits presetUnits(ExportPreset preset, const Character &character)
{
    switch (preset) {
    case ExportPreset::MayaMotionBuilder: return ExportUnits::Default;
    case ExportPreset::Blender: return character.metresPerUnit > 0 ? ExportUnits::Metres : ExportUnits::Source;
    case ExportPreset::KeepRigUnits: break;
    }
    return ExportUnits::Source;
}

const char *presetKey(ExportPreset preset)
{
    switch (preset) {
    case ExportPreset::MayaMotionBuilder: return "maya";
    case ExportPreset::Blender: return "blender";
    case ExportPreset::KeepRigUnits: break;
    }
    return "source";
}

std::optional<ExportPreset> presetFromKey(std::string_view key)
{
    for (ExportPreset p : {ExportPreset::MayaMotionBuilder, ExportPreset::Blender, ExportPreset::KeepRigUnits})
        if (key == presetKey(p))
            return p;
    return std::nullopt;
}

std::string describeFileUnit(const FileUnits &units)
{
    if (!(units.metresPerUnit > 0))
        return "1 unit = 1 unit of the rig";
    const double cm = units.metresPerUnit * 100;
    std::ostringstream out;
    out.precision(6);
    if (std::abs(cm - 100) < 1e-9)
        out << "1 unit = 1 m";
    else if (cm >= 100)
        out << "1 unit = " << cm / 100 << " m";
    else
        out << "1 unit = " << cm << " cm";
    return out.str();
}

Skeleton scaledSkeleton(const Skeleton &skeleton, double scale)
{
    Skeleton out = skeleton;
    for (Vec3 &t : out.restTranslations)
        t *= scale;
    return out;
}

Character scaledCharacter(const Character &character, double scale)
{
    Character out = character;
    if (scale == 1.0)
        return out;
    out.skeleton = scaledSkeleton(character.skeleton, scale);
    const float s = static_cast<float>(scale);
    for (SkinnedMesh &mesh : out.meshes)
        for (Vec3f &p : mesh.positions)
            p *= s;
    out.height *= scale;
    out.restExtent *= scale;
    if (out.metresPerUnit > 0)
        out.metresPerUnit /= scale;
    return out;
}

} // namespace linea
