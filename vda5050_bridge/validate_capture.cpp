// roomwise-vda5050-validate: checks captured VDA 5050 traffic against the official 2.1.0
// schemas and the topics' QoS and retained rules. Input (stdin), one message per line as
// `mosquitto_sub -q 1 -F '%t %q %r %p'` writes it:
// "<topic> <qos> <retained 0|1> <payload>" (with -q 1 the delivered QoS is the publisher's
// for QoS 0 and 1). Prints a count per topic and every violation;
// exit status 1 if there was any (or no message at all).

#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "vda5050_bridge/message_decoder.hpp"
#include "vda5050_bridge/topics.hpp"

int main() {
    using namespace roomwise::vda5050;
    auto validator = SchemaValidator::create();
    if (!validator.ok()) {
        std::cerr << validator.status().message() << "\n";
        return 2;
    }
    MessageDecoder decoder(*validator);
    std::map<std::string, int> counts;
    int bad = 0;
    int total = 0;
    std::string line;
    while (std::getline(std::cin, line)) {
        if (line.empty()) continue;
        std::istringstream in(line);
        std::string topic;
        int qos = -1;
        int retained = -1;
        in >> topic >> qos >> retained;
        std::string payload;
        std::getline(in, payload);
        if (!payload.empty() && payload.front() == ' ') payload.erase(0, 1);
        ++total;
        const auto parsed = parse_topic(topic);
        if (!parsed) {
            std::cout << "not a VDA 5050 topic: " << topic << "\n";
            ++bad;
            continue;
        }
        ++counts[topic_suffix(parsed->topic)];
        const auto rules = topic_rules(parsed->topic);
        if (qos != rules.qos) {
            std::cout << topic << ": QoS " << qos << ", the spec says " << rules.qos << "\n";
            ++bad;
        }
        // A broker forwards a live message with the retained flag cleared (MQTT 3.1.1 section
        // 3.3.1.3); only messages from its retained store carry it. So: a retained message on a
        // topic the spec does not retain is a violation; the retained snapshot taken at the end
        // (mosquitto_sub --retained-only) shows that connection and factsheet were retained.
        if (retained == 1 && !rules.retained) {
            std::cout << topic << ": retained, the spec says it must not be\n";
            ++bad;
        }
        auto r = decoder.decode(parsed->topic, payload);
        if (auto* rej = std::get_if<Rejection>(&r)) {
            std::cout << topic << ": " << rej->message << "\n  " << payload.substr(0, 300) << "\n";
            ++bad;
        }
    }
    std::cout << "validated " << total << " messages:";
    for (const auto& [t, n] : counts) std::cout << " " << t << "=" << n;
    std::cout << "; " << bad << " violations\n";
    return bad == 0 && total > 0 ? 0 : 1;
}
