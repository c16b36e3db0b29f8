#include "world/world.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "world/map_file.hpp"

namespace roomwise::world {
namespace {

using domain::CellState;
using domain::Point2;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kData = ROOMWISE_TEST_DATA_DIR;
const std::string kOffice = std::string(ROOMWISE_OFFICE_DIR) + "/building.yaml";

std::string load_error(const std::string& file) {
    const auto w = load_world(kData + "/broken/" + file);
    EXPECT_FALSE(w.ok()) << file << " loaded although it is broken";
    return w.ok() ? std::string() : std::string(w.status().message());
}

TEST(LoadWorld, DefaultOfficeLoads) {
    const auto w = load_world(kOffice);
    ASSERT_TRUE(w.ok()) << w.status();
    EXPECT_EQ(w->grid.width(), 1000);
    EXPECT_EQ(w->grid.height(), 400);
    EXPECT_DOUBLE_EQ(w->grid.resolution_m(), 0.05);
    EXPECT_EQ(w->building.rooms.size(), 16u);
    EXPECT_EQ(w->building.doors.size(), 16u);
    EXPECT_GE(w->building.stations.size(), 3u);
    ASSERT_TRUE(w->robot.radius_m.has_value());
    EXPECT_DOUBLE_EQ(*w->robot.radius_m, 0.25);
    for (const auto& r : w->building.rooms) {
        EXPECT_NE(w->building.door_of_room(r.id), nullptr) << r.name;
        EXPECT_FALSE(r.kind.empty());
    }
    // Corridor free, wall occupied, room interior free.
    EXPECT_EQ(w->cell_state({25.0, 10.0}), CellState::kFree);
    EXPECT_EQ(w->cell_state({5.0, 8.5}), CellState::kOccupied);
    EXPECT_EQ(w->cell_state({3.0, 4.0}), CellState::kFree);
}

TEST(LoadWorld, LBuildingLoadsWithOffsetOriginAndUnknownCells) {
    const auto w = load_world(kData + "/l_building/building.yaml");
    ASSERT_TRUE(w.ok()) << w.status();
    EXPECT_EQ(w->building.rooms.size(), 4u);
    EXPECT_EQ(w->building.doors.size(), 4u);
    EXPECT_FALSE(w->robot.radius_m.has_value());
    EXPECT_DOUBLE_EQ(w->grid.origin().x_m, -2.0);
    EXPECT_DOUBLE_EQ(w->grid.origin().y_m, -1.0);
    EXPECT_EQ(w->cell_state({10.0, 10.0}), CellState::kUnknown);
    EXPECT_EQ(w->cell_state({5.0, 0.5}), CellState::kFree);
    EXPECT_DOUBLE_EQ(w->building.door(11)->init_open_possibility, 0.5);  // default
}

TEST(LoadWorld, ImageRowZeroIsTheTop) {
    // The L building's unknown block is in the upper right of the map: image rows near 0.
    const auto g = load_occupancy_grid(kData + "/l_building/map.yaml");
    ASSERT_TRUE(g.ok()) << g.status();
    EXPECT_EQ(g->at({g->width() - 5, g->height() - 5}), CellState::kUnknown);
    EXPECT_EQ(g->at({5, 5}), CellState::kFree);  // lower left: corner of the L
}

TEST(LoadWorld, ValidateTargetReasons) {
    const auto w = load_world(kData + "/l_building/building.yaml");
    ASSERT_TRUE(w.ok()) << w.status();
    EXPECT_TRUE(w->validate_target({5.0, 0.5}).ok());
    EXPECT_THAT(std::string(w->validate_target({50.0, 0.5}).message()),
                AllOf(HasSubstr("outside the map"), HasSubstr("50.000")));
    EXPECT_THAT(std::string(w->validate_target({4.0, 4.0}).message()), HasSubstr("occupied"));
    EXPECT_THAT(std::string(w->validate_target({10.0, 10.0}).message()), HasSubstr("unknown"));
    EXPECT_EQ(w->validate_target({10.0, 10.0}).code(), absl::StatusCode::kInvalidArgument);
}

TEST(LoadWorld, RoomLookupOnEdgesAndCorners) {
    const auto w = load_world(kOffice);
    ASSERT_TRUE(w.ok()) << w.status();
    const auto& b = w->building;
    const auto* r1 = w->room(1);
    ASSERT_NE(r1, nullptr);
    EXPECT_EQ(b.room_at({r1->x_min_m, r1->y_min_m}), 1);  // corner, inclusive
    EXPECT_EQ(b.room_at({r1->x_max_m, r1->y_max_m}), 1);
    EXPECT_EQ(b.room_at({r1->x_max_m, (r1->y_min_m + r1->y_max_m) / 2}), 1);  // edge
    EXPECT_EQ(b.room_at({r1->x_max_m + 0.01, 4.0}), std::nullopt);             // in the wall
    EXPECT_EQ(b.room_at({25.0, 10.0}), std::nullopt);                          // corridor
    EXPECT_EQ(b.room_at({3.0, 15.0}), 9);
}

TEST(LoadWorld, DoorsCrossed) {
    const auto w = load_world(kOffice);
    ASSERT_TRUE(w.ok()) << w.status();
    const auto& b = w->building;
    EXPECT_TRUE(b.doors_between({3.0, 4.0}, {4.0, 5.0}).empty());  // inside room 1
    EXPECT_EQ(b.doors_between({25.0, 10.0}, {3.0, 4.0}), (std::vector<domain::DoorId>{1}));
    EXPECT_EQ(b.doors_between({3.0, 4.0}, {3.0, 15.0}), (std::vector<domain::DoorId>{1, 9}));
    EXPECT_TRUE(b.doors_between({2.0, 10.0}, {40.0, 10.0}).empty());
}

TEST(LoadWorldErrors, MissingAndMalformedFiles) {
    EXPECT_THAT(load_error("missing_map.yaml"), AllOf(HasSubstr("missing_map.yaml"), HasSubstr("map: missing")));
    EXPECT_THAT(load_error("missing_map_file.yaml"), AllOf(HasSubstr("no_such_map.yaml"), HasSubstr("cannot open")));
    EXPECT_THAT(load_error("malformed.yaml"), AllOf(HasSubstr("malformed.yaml"), HasSubstr("malformed YAML")));
    // Found by the building_loader fuzzer: a map path naming a directory terminated the loader
    // (yaml-cpp's read threw std::ios_failure).
    EXPECT_THAT(load_error("map_is_directory.yaml"), HasSubstr("is a directory"));
    EXPECT_THAT(load_error("no_such_building.yaml"), HasSubstr("cannot open"));
    EXPECT_THAT(load_error("truncated_pgm.yaml"), AllOf(HasSubstr("truncated.pgm"), HasSubstr("truncated")));
    EXPECT_THAT(load_error("negative_resolution.yaml"),
                AllOf(HasSubstr("negative_resolution_map.yaml"), HasSubstr("resolution"), HasSubstr("-0.1")));
}

TEST(LoadWorldErrors, FieldsNameFileFieldAndValue) {
    EXPECT_THAT(load_error("bad_type.yaml"),
                AllOf(HasSubstr("bad_type.yaml"), HasSubstr("rooms[0].x_min"), HasSubstr("'wide'")));
    EXPECT_THAT(load_error("missing_field.yaml"),
                AllOf(HasSubstr("missing_field.yaml"), HasSubstr("rooms[0].kind"), HasSubstr("missing")));
}

TEST(LoadWorldErrors, Doors) {
    EXPECT_THAT(load_error("door_far.yaml"),
                AllOf(HasSubstr("doors[1]"), HasSubstr("id 12"), HasSubstr("(11.650, -1.300)"),
                      HasSubstr("3.00 m from room 2")));
    EXPECT_THAT(load_error("door_inside_room.yaml"),
                AllOf(HasSubstr("doors[0]"), HasSubstr("inside room 1"), HasSubstr("(7.300, 3.000)")));
    EXPECT_THAT(load_error("door_outside_map.yaml"),
                AllOf(HasSubstr("doors[0]"), HasSubstr("outside the map"), HasSubstr("(14.300, 4.000)")));
    EXPECT_THAT(load_error("door_unknown_room.yaml"),
                AllOf(HasSubstr("doors[0].room"), HasSubstr("room 7 does not exist")));
}

TEST(LoadWorldErrors, RoomsAndStations) {
    EXPECT_THAT(load_error("overlapping_rooms.yaml"),
                AllOf(HasSubstr("rooms[1]"), HasSubstr("overlaps room 1")));
    EXPECT_THAT(load_error("duplicate_room_id.yaml"),
                AllOf(HasSubstr("rooms[1].id"), HasSubstr("duplicate room id 1")));
    EXPECT_THAT(load_error("station_occupied.yaml"),
                AllOf(HasSubstr("charging_stations[1]"), HasSubstr("(4.000, 4.000)"), HasSubstr("occupied")));
    EXPECT_THAT(load_error("station_unknown.yaml"),
                AllOf(HasSubstr("charging_stations[1]"), HasSubstr("unknown")));
}

}  // namespace
}  // namespace roomwise::world
