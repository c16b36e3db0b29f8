#include "common/proto_convert.hpp"

#include <cstddef>

#include "absl/strings/str_cat.h"

namespace roomwise::common {

domain::Timestamp from_proto(const google::protobuf::Timestamp& t) {
    return domain::Timestamp{std::chrono::duration_cast<domain::Timestamp::duration>(
        std::chrono::seconds{t.seconds()} + std::chrono::nanoseconds{t.nanos()})};
}

google::protobuf::Timestamp to_proto(domain::Timestamp t) {
    using namespace std::chrono;
    const auto ns = duration_cast<nanoseconds>(t.time_since_epoch()).count();
    google::protobuf::Timestamp out;
    auto secs = ns / 1'000'000'000;
    auto nanos = ns % 1'000'000'000;
    if (nanos < 0) {
        nanos += 1'000'000'000;
        --secs;
    }
    out.set_seconds(secs);
    out.set_nanos(static_cast<int32_t>(nanos));
    return out;
}

domain::Pose2 from_proto(const roomwise::v1::Pose& p) { return {p.x(), p.y(), p.yaw()}; }

roomwise::v1::Pose to_proto(const domain::Pose2& p) {
    roomwise::v1::Pose out;
    out.set_x(p.x_m);
    out.set_y(p.y_m);
    out.set_yaw(p.yaw_rad);
    return out;
}

domain::Point2 from_proto(const roomwise::v1::Point& p) { return {p.x(), p.y()}; }

roomwise::v1::Point to_proto(domain::Point2 p) {
    roomwise::v1::Point out;
    out.set_x(p.x_m);
    out.set_y(p.y_m);
    return out;
}

namespace {

/// A cell value of Building.occupancy_rle (as a ROS map: 0 free, 100 occupied, -1 unknown; any
/// other value is not free, as the agent's int8 grid held it).
domain::CellState cell_state(int32_t value) {
    const auto v = static_cast<int8_t>(value);
    if (v == 0) return domain::CellState::kFree;
    return v < 0 ? domain::CellState::kUnknown : domain::CellState::kOccupied;
}

/// The grid of Building.occupancy_rle: run-length pairs (value, count) in image order, row 0 at
/// the top (max y). The one place the message's rows are flipped to the grid's, row 0 at the
/// bottom (environment_service.cpp encodes them).
absl::StatusOr<domain::OccupancyGrid> occupancy_grid(const roomwise::v1::Building& b) {
    const int width = b.width();
    const int height = b.height();
    if (width <= 0 || height <= 0 || !(b.resolution() > 0.0)) {
        return absl::InvalidArgumentError(absl::StrCat("bad grid geometry: width ", width,
                                                       ", height ", height, ", resolution ",
                                                       b.resolution()));
    }
    const auto& rle = b.occupancy_rle();
    if (rle.size() % 2 != 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("occupancy_rle has an odd length ", rle.size()));
    }
    const auto w = static_cast<std::size_t>(width);
    const auto cells = w * static_cast<std::size_t>(height);
    std::vector<domain::CellState> out(cells, domain::CellState::kUnknown);
    std::size_t decoded = 0;  // cells so far, in image order
    for (int i = 0; i < rle.size(); i += 2) {
        const int32_t count = rle[i + 1];
        if (count < 0 || decoded + static_cast<std::size_t>(count) > cells) {
            return absl::InvalidArgumentError(absl::StrCat("occupancy_rle run ", i / 2, " of ",
                                                           count, " cells overflows ", cells,
                                                           " cells"));
        }
        const auto state = cell_state(rle[i]);
        for (int32_t k = 0; k < count; ++k, ++decoded) {
            const std::size_t image_row = decoded / w;
            const std::size_t y = static_cast<std::size_t>(height) - 1 - image_row;
            out[y * w + decoded % w] = state;
        }
    }
    if (decoded != cells) {
        return absl::InvalidArgumentError(
            absl::StrCat("occupancy_rle decodes to ", decoded, " cells, expected ", cells));
    }
    return domain::OccupancyGrid(width, height, b.resolution(),
                                 domain::Point2{b.origin_x(), b.origin_y()}, std::move(out));
}

}  // namespace

absl::StatusOr<domain::BuildingMap> from_proto(const roomwise::v1::Building& b) {
    auto grid = occupancy_grid(b);
    if (!grid.ok()) return grid.status();
    domain::BuildingMap out{{b.name(), {}, {}, {}}, std::move(*grid)};
    for (const auto& r : b.rooms()) {
        out.building.rooms.push_back(
            {r.id(), r.name(), r.kind(), r.x_min(), r.x_max(), r.y_min(), r.y_max()});
    }
    for (const auto& d : b.doors()) {
        out.building.doors.push_back({d.id(), d.name(), from_proto(d.position()), d.room_id()});
    }
    for (const auto& s : b.stations()) {
        out.building.stations.push_back({s.id(), s.name(), from_proto(s.position())});
    }
    return out;
}

void apply_clock_info(const roomwise::v1::ClockInfo& info, domain::ScaledClock& clock) {
    const double speed = info.speed() > 0.0 ? info.speed() : 1.0;
    const domain::Timestamp epoch = info.has_epoch() ? from_proto(info.epoch()) : domain::wall_now();
    const domain::Timestamp anchor = info.has_wall_anchor() ? from_proto(info.wall_anchor()) : epoch;
    clock.reset(epoch, speed, anchor);
}

std::vector<uint64_t> settled_measurement_ids(const roomwise::v1::Ack& ack) {
    std::vector<uint64_t> ids(ack.measurement_ids().begin(), ack.measurement_ids().end());
    for (const auto& r : ack.rejected_measurements()) ids.push_back(r.measurement_id());
    return ids;
}

}  // namespace roomwise::common
