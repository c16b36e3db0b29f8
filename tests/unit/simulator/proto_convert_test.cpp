#include "common/proto_convert.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "domain/clock.hpp"

namespace roomwise::common {
namespace {

using namespace std::chrono_literals;

domain::Timestamp t0() { return domain::Timestamp{} + std::chrono::hours(24 * 20000); }

TEST(ApplyClockInfo, ReanchorsTheCoresScaledClock) {
    const auto wall = domain::wall_now();
    roomwise::v1::ClockInfo info;
    *info.mutable_epoch() = to_proto(t0());
    *info.mutable_wall_anchor() = to_proto(wall);
    info.set_speed(60.0);
    domain::ScaledClock clock;  // real time until the ClockInfo arrives
    apply_clock_info(info, clock);
    EXPECT_DOUBLE_EQ(clock.speed(), 60.0);
    EXPECT_EQ(clock.at(wall), t0());
    EXPECT_EQ(clock.at(wall + 1s), t0() + 60s);
}

TEST(ApplyClockInfo, ANonPositiveSpeedIsRealTimeAndAMissingEpochIsNow) {
    roomwise::v1::ClockInfo info;
    info.set_speed(0.0);
    domain::ScaledClock clock(t0(), 10.0);
    apply_clock_info(info, clock);
    EXPECT_DOUBLE_EQ(clock.speed(), 1.0);
    EXPECT_LT(std::chrono::abs(clock.now() - domain::wall_now()), 5s);
}

// A 3 x 2 grid at origin (1, 2), 1 m cells, as the server sends it: image order, the top row
// (max y) first. Top row free, unknown, free; bottom row occupied, occupied, free.
roomwise::v1::Building three_by_two(std::vector<int32_t> rle) {
    roomwise::v1::Building b;
    b.set_name("tiny");
    b.set_origin_x(1.0);
    b.set_origin_y(2.0);
    b.set_resolution(1.0);
    b.set_width(3);
    b.set_height(2);
    for (const auto v : rle) b.add_occupancy_rle(v);
    return b;
}

TEST(BuildingFromProto, FlipsTheTopFirstRowsToTheGridsLowerLeftOrigin) {
    auto b = three_by_two({0, 1, -1, 1, 0, 1, 100, 2, 0, 1});
    auto* room = b.add_rooms();
    room->set_id(4);
    room->set_kind("office");
    room->set_x_min(1.0);
    room->set_x_max(2.0);
    room->set_y_min(2.0);
    room->set_y_max(3.0);
    auto* door = b.add_doors();
    door->set_id(7);
    door->set_room_id(4);
    door->mutable_position()->set_x(2.5);
    door->mutable_position()->set_y(3.5);
    auto* station = b.add_stations();
    station->set_id(9);
    station->mutable_position()->set_x(3.5);
    station->mutable_position()->set_y(2.5);

    const auto map = from_proto(b);
    ASSERT_TRUE(map.ok()) << map.status().message();
    const auto& g = map->grid;
    ASSERT_EQ(g.width(), 3);
    ASSERT_EQ(g.height(), 2);
    EXPECT_EQ(g.origin(), (domain::Point2{1.0, 2.0}));
    // Cell (0, 0) is the lower left corner: the message's last row, first column.
    EXPECT_EQ(g.at({0, 0}), domain::CellState::kOccupied);
    EXPECT_EQ(g.at({1, 0}), domain::CellState::kOccupied);
    EXPECT_EQ(g.at({2, 0}), domain::CellState::kFree);
    EXPECT_EQ(g.at({0, 1}), domain::CellState::kFree);
    EXPECT_EQ(g.at({1, 1}), domain::CellState::kUnknown);
    EXPECT_EQ(g.at({2, 1}), domain::CellState::kFree);
    EXPECT_EQ(g.state_at({1.5, 2.5}), domain::CellState::kOccupied);
    EXPECT_EQ(g.state_at({2.5, 3.5}), domain::CellState::kUnknown);
    EXPECT_FALSE(g.state_at({4.5, 2.5}).has_value());

    EXPECT_EQ(map->building.name, "tiny");
    ASSERT_EQ(map->building.rooms.size(), 1U);
    EXPECT_EQ(map->building.room_at({1.5, 2.5}), 4);
    ASSERT_NE(map->building.door(7), nullptr);
    EXPECT_EQ(map->building.door(7)->position, (domain::Point2{2.5, 3.5}));
    ASSERT_NE(map->building.station(9), nullptr);
    EXPECT_EQ(map->building.station(9)->position, (domain::Point2{3.5, 2.5}));
}

TEST(BuildingFromProto, RefusesAnUndecodableGrid) {
    EXPECT_TRUE(from_proto(three_by_two({0, 6})).ok());
    EXPECT_FALSE(from_proto(three_by_two({0, 5})).ok()) << "too few cells";
    EXPECT_FALSE(from_proto(three_by_two({0, 7})).ok()) << "too many cells";
    EXPECT_FALSE(from_proto(three_by_two({0, 6, 100})).ok()) << "odd length";
    EXPECT_FALSE(from_proto(three_by_two({0, -1, 0, 7})).ok()) << "negative run";
    auto no_cells = three_by_two({});
    no_cells.set_width(0);
    EXPECT_FALSE(from_proto(no_cells).ok());
    auto bad_resolution = three_by_two({0, 6});
    bad_resolution.set_resolution(0.0);
    EXPECT_FALSE(from_proto(bad_resolution).ok());
}

}  // namespace
}  // namespace roomwise::common
