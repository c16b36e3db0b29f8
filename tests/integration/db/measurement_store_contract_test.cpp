#include "db/building_repository.hpp"
#include "db/environment_repository.hpp"
#include "db/measurement_repository.hpp"
#include "db/task_repository.hpp"
#include "measurement_store_contract.hpp"
#include "pg_fixture.hpp"

namespace roomwise::contract {
namespace {

/// The measurement and environment contract on PostgreSQL: emptied tables, the contract
/// building loaded with BuildingRepository (hourly slots).
struct PgBackend {
    void make(const domain::Building& building) {
        auto& pool = db::testing::PgEnvironment::get().pool();
        pool.acquire()->exec(kTruncate);
        EXPECT_TRUE(db::BuildingRepository(pool).load_building(building).ok());
        store = std::make_unique<db::MeasurementRepository>(pool);
        env = std::make_unique<db::EnvironmentRepository>(pool);
        tasks = std::make_unique<db::TaskRepository>(pool);
    }
    services::MeasurementStore& measurements() { return *store; }
    services::EnvironmentStore& environment() { return *env; }
    domain::AllocationSnapshot snapshot() { return tasks->load_snapshot(); }
    std::optional<std::pair<double, bool>> robot(const domain::RobotId& id) {
        for (const auto& r : env->list_robots()) {
            if (r.id == id) return std::pair(r.battery_pct.value_or(-1.0), r.connected);
        }
        return std::nullopt;
    }
    static double prior_pseudo_count() { return domain::PossibilityLearning{}.pseudo_count; }
    static constexpr db::Statement kTruncate{
        "measurement_contract_truncate",
        "TRUNCATE rooms, doors, positions, custom_points, robots, charging_stations, tasks,"
        " measurements, open_possibilities RESTART IDENTITY CASCADE"};
    std::unique_ptr<db::MeasurementRepository> store;
    std::unique_ptr<db::EnvironmentRepository> env;
    std::unique_ptr<db::TaskRepository> tasks;
};

INSTANTIATE_TYPED_TEST_SUITE_P(Pg, MeasurementStoreContract, ::testing::Types<PgBackend>);

}  // namespace
}  // namespace roomwise::contract
