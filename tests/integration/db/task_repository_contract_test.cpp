#include "db/building_repository.hpp"
#include "db/task_repository.hpp"
#include "pg_fixture.hpp"
#include "task_store_contract.hpp"

namespace roomwise::contract {
namespace {

/// The TaskStore contract on PostgreSQL: every test starts from emptied tables and the
/// contract building loaded with BuildingRepository.
struct PgBackend {
    std::unique_ptr<services::TaskStore> make(const domain::Building& building) {
        auto& pool = db::testing::PgEnvironment::get().pool();
        pool.acquire()->exec(kTruncate);
        EXPECT_TRUE(db::BuildingRepository(pool).load_building(building).ok());
        return std::make_unique<db::TaskRepository>(pool);
    }
    static constexpr db::Statement kTruncate{
        "contract_truncate",
        "TRUNCATE rooms, doors, positions, custom_points, robots, charging_stations, tasks,"
        " measurements, open_possibilities RESTART IDENTITY CASCADE"};
};

INSTANTIATE_TYPED_TEST_SUITE_P(Pg, TaskStoreContract, ::testing::Types<PgBackend>);

}  // namespace
}  // namespace roomwise::contract
