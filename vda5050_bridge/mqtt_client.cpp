#include "vda5050_bridge/mqtt_client.hpp"

#include <mqtt/async_client.h>

#include <mutex>

#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace roomwise::vda5050 {

struct MqttClient::Impl {
    Impl(BrokerConfig c, std::optional<OutgoingMessage> w)
        : config(std::move(c)),
          will(std::move(w)),
          client(absl::StrCat(config.tls ? "ssl://" : "tcp://", config.host, ":", config.port),
                 config.client_id, mqtt::create_options(MQTTVERSION_3_1_1)) {}

    void resubscribe() {
        std::vector<std::pair<std::vector<std::string>, int>> subs;
        {
            std::lock_guard lock(mu);
            subs = subscriptions;
        }
        for (const auto& [filters, qos] : subs) {
            for (const auto& f : filters) {
                try {
                    client.subscribe(f, qos);
                } catch (const mqtt::exception& e) {
                    spdlog::warn("mqtt: subscribe {} failed: {}", f, e.what());
                }
            }
        }
    }

    BrokerConfig config;
    std::optional<OutgoingMessage> will;
    mqtt::async_client client;
    std::mutex mu;
    std::vector<std::pair<std::vector<std::string>, int>> subscriptions;
    MessageHandler message_handler;
    ConnectedHandler connected_handler;
};

MqttClient::MqttClient(BrokerConfig config, std::optional<OutgoingMessage> will)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(will))) {
    impl_->client.set_message_callback([this](mqtt::const_message_ptr msg) {
        MessageHandler h;
        {
            std::lock_guard lock(impl_->mu);
            h = impl_->message_handler;
        }
        if (h) h(msg->get_topic(), msg->to_string());
    });
    impl_->client.set_connected_handler([this](const std::string&) {
        spdlog::info("mqtt: connected to {}:{} as {}", impl_->config.host, impl_->config.port,
                     impl_->config.client_id);
        impl_->resubscribe();
        ConnectedHandler h;
        {
            std::lock_guard lock(impl_->mu);
            h = impl_->connected_handler;
        }
        if (h) h();
    });
    impl_->client.set_connection_lost_handler([this](const std::string& cause) {
        spdlog::warn("mqtt: connection to {}:{} lost ({}), reconnecting", impl_->config.host,
                     impl_->config.port, cause);
    });
}

MqttClient::~MqttClient() {
    try {
        if (impl_->client.is_connected())
            impl_->client.disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception&) {
        // Shutting down anyway.
    }
}

void MqttClient::on_message(MessageHandler handler) {
    std::lock_guard lock(impl_->mu);
    impl_->message_handler = std::move(handler);
}

void MqttClient::on_connected(ConnectedHandler handler) {
    std::lock_guard lock(impl_->mu);
    impl_->connected_handler = std::move(handler);
}

void MqttClient::subscribe(std::vector<std::string> topic_filters, int qos) {
    {
        std::lock_guard lock(impl_->mu);
        impl_->subscriptions.emplace_back(topic_filters, qos);
    }
    if (!impl_->client.is_connected()) return;
    for (const auto& f : topic_filters) {
        try {
            impl_->client.subscribe(f, qos);
        } catch (const mqtt::exception& e) {
            spdlog::warn("mqtt: subscribe {} failed: {}", f, e.what());
        }
    }
}

absl::Status MqttClient::connect(std::chrono::milliseconds timeout) {
    const auto& c = impl_->config;
    auto builder =
        mqtt::connect_options_builder()
            .clean_session(true)
            .keep_alive_interval(c.keep_alive)
            .connect_timeout(std::chrono::duration_cast<std::chrono::seconds>(timeout))
            .automatic_reconnect(std::chrono::milliseconds(250), std::chrono::seconds(5));
    if (!c.username.empty()) builder.user_name(c.username).password(c.password);
    if (impl_->will) {
        builder.will(mqtt::message(impl_->will->topic, impl_->will->payload, impl_->will->qos,
                                   impl_->will->retained));
    }
    if (c.tls) {
        auto ssl = mqtt::ssl_options_builder();
        if (!c.tls_ca_file.empty()) ssl.trust_store(c.tls_ca_file);
        if (!c.tls_cert_file.empty()) ssl.key_store(c.tls_cert_file);
        if (!c.tls_key_file.empty()) ssl.private_key(c.tls_key_file);
        ssl.enable_server_cert_auth(!c.tls_insecure).verify(!c.tls_insecure);
        builder.ssl(ssl.finalize());
    }
    try {
        auto tok = impl_->client.connect(builder.finalize());
        if (!tok->wait_for(timeout)) {
            return absl::UnavailableError(absl::StrCat(
                "broker ", c.host, ":", c.port, " did not answer within ", timeout.count(), " ms"));
        }
    } catch (const mqtt::exception& e) {
        return absl::UnavailableError(
            absl::StrCat("cannot connect to broker ", c.host, ":", c.port, ": ", e.what()));
    }
    return absl::OkStatus();
}

absl::Status MqttClient::publish(const OutgoingMessage& m) {
    if (!impl_->client.is_connected()) {
        return absl::UnavailableError(
            absl::StrCat("not connected to the broker; ", m.topic, " not published"));
    }
    try {
        impl_->client.publish(m.topic, m.payload.data(), m.payload.size(), m.qos, m.retained);
    } catch (const mqtt::exception& e) {
        return absl::UnavailableError(absl::StrCat("publish ", m.topic, ": ", e.what()));
    }
    return absl::OkStatus();
}

void MqttClient::disconnect(const std::optional<OutgoingMessage>& before) {
    try {
        if (before && impl_->client.is_connected()) {
            impl_->client
                .publish(before->topic, before->payload.data(), before->payload.size(), before->qos,
                         before->retained)
                ->wait_for(std::chrono::seconds(2));
        }
        if (impl_->client.is_connected())
            impl_->client.disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception& e) {
        spdlog::warn("mqtt: disconnect: {}", e.what());
    }
}

bool MqttClient::connected() const { return impl_->client.is_connected(); }

}  // namespace roomwise::vda5050
