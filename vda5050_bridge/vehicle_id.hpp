#pragma once

#include <string>

namespace roomwise::vda5050 {

/// Who a vehicle is on the broker: the first levels of its topics (VDA 5050 section 6.5).
struct VehicleId {
    std::string interface_name = "uagv";
    std::string manufacturer;
    std::string serial_number;

    friend bool operator==(const VehicleId&, const VehicleId&) = default;
};

}  // namespace roomwise::vda5050
