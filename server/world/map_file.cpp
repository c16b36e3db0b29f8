#include "world/map_file.hpp"

#include <cmath>

#include "world/pgm_image.hpp"
#include "world/yaml_fields.hpp"

namespace roomwise::world {

using detail::FieldPath;

absl::StatusOr<domain::OccupancyGrid> load_occupancy_grid(const std::filesystem::path& map_yaml) {
    ROOMWISE_ASSIGN_OR_RETURN(const YAML::Node root, detail::load_yaml_file(map_yaml.string()));
    const FieldPath at{map_yaml.string(), ""};
    if (!root.IsMap()) {
        return absl::InvalidArgumentError(absl::StrCat(map_yaml.string(), ": expected a map at the top level"));
    }
    ROOMWISE_ASSIGN_OR_RETURN(const std::string image, detail::get_string(root, at, "image"));
    ROOMWISE_ASSIGN_OR_RETURN(const double resolution, detail::get_double(root, at, "resolution"));
    if (!(resolution > 0.0) || !std::isfinite(resolution)) {
        return absl::InvalidArgumentError(
            absl::StrCat(at.child("resolution").str(), ": must be > 0, got ", resolution));
    }
    const YAML::Node origin = root["origin"];
    // IsDefined first: yaml-cpp throws InvalidNode from IsSequence() on a missing key, which
    // ended the server with std::terminate (found with tests/fuzz/building_loader_fuzzer).
    if (!origin.IsDefined() || !origin.IsSequence() || origin.size() != 3) {
        return absl::InvalidArgumentError(absl::StrCat(
            at.child("origin").str(), ": expected [x, y, yaw], got ", detail::show(origin)));
    }
    double o[3];
    for (std::size_t i = 0; i < 3; ++i) {
        ROOMWISE_ASSIGN_OR_RETURN(o[i], detail::as<double>(origin[i], at.child("origin").index(i),
                                                           "a number"));
    }
    if (std::abs(o[2]) > 1e-9) {
        return absl::InvalidArgumentError(absl::StrCat(
            at.child("origin").str(), ": rotated maps are not supported (yaw ", o[2],
            "); rotate the image instead"));
    }
    ROOMWISE_ASSIGN_OR_RETURN(const double occ, detail::get_double(root, at, "occupied_thresh"));
    ROOMWISE_ASSIGN_OR_RETURN(const double free, detail::get_double(root, at, "free_thresh"));
    if (!(free >= 0.0 && free <= occ && occ <= 1.0)) {
        return absl::InvalidArgumentError(absl::StrCat(
            map_yaml.string(), ": need 0 <= free_thresh <= occupied_thresh <= 1, got free_thresh ",
            free, ", occupied_thresh ", occ));
    }
    int negate = 0;
    if (detail::has(root, "negate")) {
        ROOMWISE_ASSIGN_OR_RETURN(negate, detail::get_int(root, at, "negate"));
    }
    if (detail::has(root, "mode")) {
        ROOMWISE_ASSIGN_OR_RETURN(const std::string mode, detail::get_string(root, at, "mode"));
        if (mode != "trinary") {
            return absl::InvalidArgumentError(absl::StrCat(
                at.child("mode").str(), ": only 'trinary' is supported, got '", mode, "'"));
        }
    }
    const std::filesystem::path image_path =
        std::filesystem::path(image).is_absolute() ? std::filesystem::path(image)
                                                   : map_yaml.parent_path() / image;
    ROOMWISE_ASSIGN_OR_RETURN(const PgmImage img, read_pgm(image_path));

    std::vector<domain::CellState> cells(img.pixels.size());
    const double maxv = img.max_value;
    for (int row = 0; row < img.height; ++row) {
        const int y = img.height - 1 - row;  // image row 0 is the top of the map
        for (int col = 0; col < img.width; ++col) {
            const double v = img.at(col, row);
            const double p = negate != 0 ? v / maxv : (maxv - v) / maxv;
            domain::CellState s = domain::CellState::kUnknown;
            if (p > occ) {
                s = domain::CellState::kOccupied;
            } else if (p < free) {
                s = domain::CellState::kFree;
            }
            cells[static_cast<std::size_t>(y) * img.width + col] = s;
        }
    }
    return domain::OccupancyGrid(img.width, img.height, resolution, domain::Point2{o[0], o[1]},
                         std::move(cells));
}

}  // namespace roomwise::world
