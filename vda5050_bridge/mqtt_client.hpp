#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace roomwise::vda5050 {

/// How to reach the broker (flags of both binaries, see docs/vda5050.md).
struct BrokerConfig {
    std::string host = "127.0.0.1";
    int port = 1883;
    std::string client_id;
    std::string username;  ///< empty: no authentication
    std::string password;
    bool tls = false;                     ///< ssl://host:port instead of tcp://
    std::string tls_ca_file;              ///< PEM CA to verify the broker (TLS)
    std::string tls_cert_file;            ///< PEM client certificate (optional, TLS)
    std::string tls_key_file;             ///< PEM key of the client certificate
    bool tls_insecure = false;            ///< do not verify the broker's certificate (tests only)
    std::chrono::seconds keep_alive{15};  ///< the spec suggests about 15 s
};

/// A message to publish, with the topic's QoS and retained flag.
struct OutgoingMessage {
    std::string topic;
    std::string payload;
    int qos = 0;
    bool retained = false;
};

/// The thin adapter around Paho's async client: connect (with last will, TLS, user/password)
/// and reconnect, subscriptions restored after each reconnect, publish, and a callback per
/// received message (called on Paho's thread; keep it short).
class MqttClient {
public:
    using MessageHandler =
        std::function<void(const std::string& topic, const std::string& payload)>;
    using ConnectedHandler = std::function<void()>;

    /// `will`: the last will the broker publishes when this client vanishes (nullopt: none).
    MqttClient(BrokerConfig config, std::optional<OutgoingMessage> will);
    ~MqttClient();
    MqttClient(const MqttClient&) = delete;
    MqttClient& operator=(const MqttClient&) = delete;

    void on_message(MessageHandler handler);
    /// Called after every (re)connect, after the subscriptions are restored.
    void on_connected(ConnectedHandler handler);
    /// Subscribe now (if connected) and after every reconnect.
    void subscribe(std::vector<std::string> topic_filters, int qos);
    /// Connect, waiting up to `timeout`; reconnects automatically afterwards.
    [[nodiscard]] absl::Status connect(std::chrono::milliseconds timeout);
    /// Publish; an error when not connected or the client refused it.
    absl::Status publish(const OutgoingMessage& message);
    /// Disconnect cleanly (no last will), after `before` is published if given.
    void disconnect(const std::optional<OutgoingMessage>& before = std::nullopt);
    [[nodiscard]] bool connected() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace roomwise::vda5050
