#include "common/proto_convert.hpp"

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

absl::StatusOr<Building> from_proto(const roomwise::v1::Building& b) {
    std::vector<int32_t> rle(b.occupancy_rle().begin(), b.occupancy_rle().end());
    auto grid = OccupancyGrid::from_rle(b.origin_x(), b.origin_y(), b.resolution(), b.width(),
                                        b.height(), rle);
    if (!grid.ok()) return grid.status();
    Building out{b.name(), std::move(*grid), {}, {}, {}};
    for (const auto& r : b.rooms()) {
        out.rooms.push_back({r.id(), r.name(), r.kind(), r.x_min(), r.x_max(), r.y_min(), r.y_max()});
    }
    for (const auto& d : b.doors()) {
        out.doors.push_back({d.id(), d.name(), from_proto(d.position()), d.room_id()});
    }
    for (const auto& s : b.stations()) {
        out.stations.push_back({s.id(), s.name(), from_proto(s.position())});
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
