#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace roomwise::world {

/// A greyscale Netpbm image, row 0 at the top as in the file.
struct PgmImage {
    int width = 0;
    int height = 0;
    int max_value = 255;
    std::vector<std::uint16_t> pixels;  ///< row-major, width * height values in 0..max_value

    [[nodiscard]] std::uint16_t at(int col, int row) const {
        return pixels[static_cast<std::size_t>(row) * width + col];
    }
};

/// Parses a PGM image, binary (P5) or ASCII (P2), 8 or 16 bit, with `#` comments in the header.
/// `name` is used in error messages.
[[nodiscard]] absl::StatusOr<PgmImage> parse_pgm(std::string_view bytes, const std::string& name);

/// Reads and parses a PGM file; errors name the file.
[[nodiscard]] absl::StatusOr<PgmImage> read_pgm(const std::filesystem::path& path);

}  // namespace roomwise::world
