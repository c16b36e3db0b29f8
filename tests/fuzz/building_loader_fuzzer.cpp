// Fuzzes the building loader end to end: the building YAML, the ROS map YAML it names and the
// PGM that names, validated together (world::load_world). The loader reads files, so the input
// is split at kSeparator lines into building.yaml / map.yaml / map.pgm in a private temporary
// folder (a RAM disk when /dev/shm exists). Seeds (corpus/building_loader) are the real fixtures
// joined the same way; tests/fuzz/make_corpus.sh rebuilds them.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "world/world.hpp"

namespace {

constexpr std::string_view kSeparator = "\n#----8<----\n";

std::filesystem::path work_dir() {
    static const std::filesystem::path dir = [] {
        const std::filesystem::path base = std::filesystem::exists("/dev/shm")
                                               ? "/dev/shm"
                                               : std::filesystem::temp_directory_path();
        auto d = base / ("roomwise-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

void write(const std::filesystem::path& p, std::string_view bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view in(reinterpret_cast<const char*>(data), size);
    std::string_view parts[3];
    for (int i = 0; i < 3; ++i) {
        const auto sep = i < 2 ? in.find(kSeparator) : std::string_view::npos;
        parts[i] = in.substr(0, sep);
        in =
            sep == std::string_view::npos ? std::string_view{} : in.substr(sep + kSeparator.size());
    }
    const auto dir = work_dir();
    write(dir / "building.yaml", parts[0]);
    write(dir / "map.yaml", parts[1]);
    write(dir / "map.pgm", parts[2]);
    const auto world = roomwise::world::load_world(dir / "building.yaml");
    if (!world.ok()) return 0;
    // Whatever loaded is self-consistent enough to query.
    for (const auto& room : world->building.rooms) {
        (void)world->validate_target(
            {(room.x_min_m + room.x_max_m) / 2, (room.y_min_m + room.y_max_m) / 2});
    }
    (void)world->validate_target({1e300, -1e300});
    return 0;
}
