#include "vda5050_bridge/broker_flags.hpp"

namespace roomwise::vda5050 {

void add_broker_flags(common::FlagParser& parser, BrokerConfig* c, int* keep_alive_s) {
    parser.add("broker-host", &c->host, "MQTT broker host");
    parser.add("broker-port", &c->port, "MQTT broker port (1883 plain, 8883 usual for TLS)");
    parser.add("broker-username", &c->username, "MQTT username (empty: none)");
    parser.add("broker-password", &c->password, "MQTT password (better: ROOMWISE_BROKER_PASSWORD)");
    parser.add("broker-tls", &c->tls, "connect to the broker with TLS");
    parser.add("broker-ca", &c->tls_ca_file, "PEM CA to verify the broker's certificate");
    parser.add("broker-cert", &c->tls_cert_file, "PEM client certificate for the broker");
    parser.add("broker-key", &c->tls_key_file, "PEM key of --broker-cert");
    parser.add("broker-tls-insecure", &c->tls_insecure,
               "do not verify the broker's certificate (tests only)");
    parser.add("broker-keep-alive-s", keep_alive_s,
               "MQTT keep-alive, seconds (the broker sends the last will after 1.5x)");
}

}  // namespace roomwise::vda5050
