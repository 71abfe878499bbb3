#include "canvas/screentiles.h"

#include <algorithm>

namespace linea {

std::vector<QRect> tileRuns(std::span<const QRect> boxes, const QRect &bounds, int tile)
{
    if (tile <= 0 || bounds.isEmpty())
        return {};
    const auto tileOf = [tile](int pixel) { return pixel >= 0 ? pixel / tile : (pixel + 1) / tile - 1; };
    const int col0 = tileOf(bounds.left()), col1 = tileOf(bounds.right());
    const int row0 = tileOf(bounds.top()), row1 = tileOf(bounds.bottom());
    const int cols = col1 - col0 + 1;
    std::vector<unsigned char> marked(size_t(cols) * (row1 - row0 + 1), 0);
    for (const QRect &box : boxes) {
        const QRect b = box.intersected(bounds);
        if (b.isEmpty())
            continue;
        for (int r = tileOf(b.top()); r <= tileOf(b.bottom()); ++r)
            std::fill_n(marked.begin() + (r - row0) * cols + (tileOf(b.left()) - col0),
                        tileOf(b.right()) - tileOf(b.left()) + 1, 1);
    }
    std::vector<QRect> runs;
    for (int r = row0; r <= row1; ++r)
        for (int c = col0; c <= col1; ++c) {
            if (!marked[size_t(r - row0) * cols + (c - col0)])
                continue;
            int end = c;
            while (end + 1 <= col1 && marked[size_t(r - row0) * cols + (end + 1 - col0)])
                ++end;
            runs.push_back(QRect(QPoint(c * tile, r * tile), QPoint((end + 1) * tile - 1, (r + 1) * tile - 1))
                               .intersected(bounds));
            c = end;
        }
    return runs;
}

} // namespace linea
