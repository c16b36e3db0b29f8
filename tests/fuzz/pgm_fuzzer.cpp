// Fuzzes the PGM (P2/P5) parser from memory. Invariant: a parsed image has width * height
// pixels, each at most max_value.
#include <cstdlib>

#include "world/pgm_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto img = roomwise::world::parse_pgm(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pgm");
    if (!img.ok()) return 0;
    if (img->width <= 0 || img->height <= 0 ||
        img->pixels.size() != static_cast<std::size_t>(img->width) * img->height) {
        std::abort();
    }
    for (auto p : img->pixels) {
        if (p > img->max_value) std::abort();
    }
    return 0;
}
