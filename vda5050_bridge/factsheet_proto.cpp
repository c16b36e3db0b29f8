#include "vda5050_bridge/factsheet_proto.hpp"

namespace roomwise::vda5050 {

v1::RobotFactsheet to_proto(const Factsheet& f) {
    v1::RobotFactsheet o;
    o.set_protocol("VDA 5050");
    o.set_protocol_version(f.version);
    o.set_manufacturer(f.manufacturer);
    o.set_serial_number(f.serial_number);
    o.set_series_name(f.series_name);
    o.set_series_description(f.series_description);
    o.set_agv_kinematic(f.agv_kinematic);
    o.set_agv_class(f.agv_class);
    if (f.max_speed_mps) o.set_max_speed_mps(*f.max_speed_mps);
    if (f.max_load_kg) o.set_max_load_kg(*f.max_load_kg);
    for (const auto& s : f.localization_types) o.add_localization_types(s);
    for (const auto& s : f.navigation_types) o.add_navigation_types(s);
    for (const auto& s : f.actions) o.add_supported_actions(s);
    return o;
}

}  // namespace roomwise::vda5050
