// libFuzzer target: the .linea project loader. Any input either fails with a message or loads a
// project whose serialisation loads again to the same text. The fast JSON reader must agree with
// the reference parser whenever it accepts a text (same DOM, point lists packed the same way).
#include "project/projectdom.h"
#include "project/projectio.h"
#include "project/projectreaderjson.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    if (const auto fast = linea::projectjson::parseFast(text)) {
        const auto reference = linea::projectdom::parse(text);
        if (!reference || *reference != *fast || reference->dump() != fast->dump())
            std::abort(); // the fast path accepted something else than the reference parser
    }
    const auto project = linea::parseProject(text);
    if (!project) {
        if (project.message().empty())
            std::abort(); // every refusal must say why
        return 0;
    }
    const std::string saved = linea::serializeProject(*project);
    const auto again = linea::parseProject(saved);
    if (!again || linea::serializeProject(*again) != saved)
        std::abort(); // what we write, we must read back exactly
    return 0;
}
