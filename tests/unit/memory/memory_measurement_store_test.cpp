#include "memory/memory_environment_store.hpp"
#include "memory/memory_measurement_store.hpp"
#include "measurement_store_contract.hpp"

namespace roomwise::contract {
namespace {

struct MemoryBackend {
    void make(const domain::Building& building) {
        tasks = std::make_unique<memory::MemoryTaskStore>(building);
        store = std::make_unique<memory::MemoryMeasurementStore>(
            *tasks, domain::PossibilityLearning{std::chrono::minutes(60), 4.0});
        env = std::make_unique<memory::MemoryEnvironmentStore>(building, *tasks, *store);
    }
    services::MeasurementStore& measurements() { return *store; }
    services::EnvironmentStore& environment() { return *env; }
    domain::AllocationSnapshot snapshot() { return tasks->load_snapshot(); }
    std::optional<std::pair<double, bool>> robot(const domain::RobotId& id) {
        auto r = env->robot(id);
        if (!r) return std::nullopt;
        return std::pair(r->battery_pct, r->connected);
    }
    static double prior_pseudo_count() { return 4.0; }
    std::unique_ptr<memory::MemoryTaskStore> tasks;
    std::unique_ptr<memory::MemoryMeasurementStore> store;
    std::unique_ptr<memory::MemoryEnvironmentStore> env;
};

INSTANTIATE_TYPED_TEST_SUITE_P(Memory, MeasurementStoreContract, ::testing::Types<MemoryBackend>);

// Beyond the contract: the stored rows keep their order and get ids from 1.
TEST(MemoryMeasurementStore, KeepsStoredRowsInOrder) {
    memory::MemoryTaskStore tasks(contract_building());
    memory::MemoryMeasurementStore store(tasks, {std::chrono::minutes(60), 4.0});
    domain::Measurement a;
    a.door_id = 2;
    a.measured_at = at(5);
    domain::Measurement b = a;
    b.door_id = 1;
    ASSERT_TRUE(store.ingest(std::vector{a, b}, at(6)).ok());
    const auto all = store.all();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].id, 1);
    EXPECT_EQ(all[0].door_id, 2);
    EXPECT_EQ(all[1].door_id, 1);
    EXPECT_EQ(all[1].received_at, std::optional(at(6)));
}

}  // namespace
}  // namespace roomwise::contract
