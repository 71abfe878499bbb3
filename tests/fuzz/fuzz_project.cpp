// libFuzzer target: the .linea project loader. Any input either fails with a message or loads a
// project whose serialisation loads again to the same text. The fast JSON reader must agree with
// the reference parser whenever it accepts a text (same DOM, point lists packed the same way).
// It runs on a 512 KB stack: recursion that grows with the input (a message printing a value
// nested 100,000 deep overflowed the 8 MB main stack, issue 16) then overflows within -max_len's
// 16 KB of input (8,000 levels), while the readers' own depth, 200 levels, fits many times over.
#include "project/projectdom.h"
#include "project/projectio.h"
#include "project/projectreaderjson.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <pthread.h>

namespace {

int check(std::string_view text)
{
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

void *run(void *text)
{
    check(*static_cast<std::string_view *>(text));
    return nullptr;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    std::string_view text(reinterpret_cast<const char *>(data), size);
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 512 * 1024);
    pthread_t thread;
    if (pthread_create(&thread, &attr, run, &text) != 0)
        std::abort();
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    return 0;
}
