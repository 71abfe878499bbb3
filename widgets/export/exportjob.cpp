#include "exportjob.h"

namespace linea {

QString exportSuffix(ExportFormat format)
{
    return QString::fromLatin1(exportExtension(format));
}

ExportSettings ExportRequest::settings() const
{
    return {format, std::filesystem::path(path.toStdU16String()), firstFrame, lastFrame, fps, units};
}

int exportFrameCount(const Project &project, const ExportRequest &request)
{
    return exportFrameCount(project, request.settings());
}

Expected<ExportSummary> exportAnimation(const Project &project, const Character &character,
                                        const ExportRequest &request, const ExportProgress &progress)
{
    return exportAnimation(project, character, request.settings(), progress);
}

} // namespace linea
