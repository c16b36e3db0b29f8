#include "world/pgm_image.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace roomwise::world {
namespace {

// Header tokens are separated by whitespace; '#' starts a comment up to the end of the line.
class Reader {
public:
    explicit Reader(std::string_view s) : s_(s) {}
    void skip_space_and_comments() {
        while (pos_ < s_.size()) {
            if (std::isspace(static_cast<unsigned char>(s_[pos_])) != 0) {
                ++pos_;
            } else if (s_[pos_] == '#') {
                while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
            } else {
                break;
            }
        }
    }
    bool read_int(long& out) {
        skip_space_and_comments();
        const std::size_t start = pos_;
        long v = 0;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_])) != 0) {
            v = v * 10 + (s_[pos_] - '0');
            if (v > 1'000'000'000L) return false;
            ++pos_;
        }
        out = v;
        return pos_ > start;
    }
    std::size_t pos() const { return pos_; }
    void advance(std::size_t n) { pos_ += n; }
    std::size_t remaining() const { return s_.size() - pos_; }
    std::string_view rest() const { return s_.substr(pos_); }

private:
    std::string_view s_;
    std::size_t pos_ = 0;
};

}  // namespace

absl::StatusOr<PgmImage> parse_pgm(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
        return absl::InvalidArgumentError(absl::StrCat(
            name, ": not a PGM image (magic must be P5 or P2, got '",
            std::string(bytes.substr(0, std::min<std::size_t>(2, bytes.size()))), "')"));
    }
    const bool binary = bytes[1] == '5';
    Reader r(bytes);
    r.advance(2);
    long w = 0;
    long h = 0;
    long maxval = 0;
    if (!r.read_int(w) || !r.read_int(h) || !r.read_int(maxval)) {
        return absl::InvalidArgumentError(
            absl::StrCat(name, ": malformed PGM header (width, height, maxval expected)"));
    }
    if (w <= 0 || h <= 0 || w > 100000 || h > 100000) {
        return absl::InvalidArgumentError(
            absl::StrCat(name, ": PGM size ", w, "x", h, " out of range"));
    }
    if (maxval <= 0 || maxval > 65535) {
        return absl::InvalidArgumentError(
            absl::StrCat(name, ": PGM maxval ", maxval, " out of range 1..65535"));
    }
    PgmImage img;
    img.width = static_cast<int>(w);
    img.height = static_cast<int>(h);
    img.max_value = static_cast<int>(maxval);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    // Every pixel takes at least one byte: check before allocating, or a 20-byte header
    // claiming 99999x99999 pixels allocates 20 GB (found with tests/fuzz/pgm_fuzzer).
    if (r.remaining() < n) {
        return absl::InvalidArgumentError(absl::StrCat(
            name, ": PGM raster truncated: ", r.remaining(), " bytes for ", w, "x", h, " pixels"));
    }
    img.pixels.resize(n);
    if (binary) {
        // Exactly one whitespace byte separates maxval from the raster.
        if (r.remaining() == 0) {
            return absl::InvalidArgumentError(absl::StrCat(name, ": PGM raster missing"));
        }
        r.advance(1);
        const std::size_t bpp = maxval > 255 ? 2 : 1;
        if (r.remaining() < n * bpp) {
            return absl::InvalidArgumentError(absl::StrCat(
                name, ": PGM raster truncated: ", r.remaining(), " bytes for ", w, "x", h,
                " pixels (", n * bpp, " bytes expected)"));
        }
        const auto* p = reinterpret_cast<const unsigned char*>(r.rest().data());
        for (std::size_t i = 0; i < n; ++i) {
            img.pixels[i] = bpp == 1 ? p[i] : static_cast<std::uint16_t>((p[2 * i] << 8) | p[2 * i + 1]);
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            long v = 0;
            if (!r.read_int(v)) {
                return absl::InvalidArgumentError(absl::StrCat(
                    name, ": PGM raster truncated or malformed at pixel ", i, " of ", n));
            }
            if (v > maxval) {
                return absl::InvalidArgumentError(absl::StrCat(
                    name, ": PGM pixel ", i, " value ", v, " exceeds maxval ", maxval));
            }
            img.pixels[i] = static_cast<std::uint16_t>(v);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (img.pixels[i] > maxval) {
            return absl::InvalidArgumentError(absl::StrCat(
                name, ": PGM pixel ", i, " value ", img.pixels[i], " exceeds maxval ", maxval));
        }
    }
    return img;
}

absl::StatusOr<PgmImage> read_pgm(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return absl::NotFoundError(absl::StrCat(path.string(), ": cannot open map image"));
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_pgm(ss.str(), path.string());
}

}  // namespace roomwise::world
