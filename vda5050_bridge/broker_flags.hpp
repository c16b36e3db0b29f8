#pragma once

#include "common/flags.hpp"
#include "vda5050_bridge/mqtt_client.hpp"

namespace roomwise::vda5050 {

/// The broker flags both binaries share (--broker-host, --broker-port, --broker-username,
/// --broker-password (better: ROOMWISE_BROKER_PASSWORD), --broker-tls, --broker-ca,
/// --broker-cert, --broker-key, --broker-tls-insecure, --broker-keep-alive-s).
void add_broker_flags(common::FlagParser& parser, BrokerConfig* config, int* keep_alive_s);

}  // namespace roomwise::vda5050
