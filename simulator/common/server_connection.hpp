#pragma once

#include <grpcpp/channel.h>
#include <grpcpp/support/channel_arguments.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/flags.hpp"

namespace roomwise::common {

/// How the agent and the simulator reach the server when it has TLS or tokens on
/// (docs/security.md). All empty: plaintext, no token (a server with auth off).
struct ServerConnection {
    std::string tls_ca;           ///< PEM CA of the server's certificate; empty: plaintext
    std::string tls_client_cert;  ///< PEM client certificate (robots, mutual TLS)
    std::string tls_client_key;   ///< its key
    std::string tls_server_name;  ///< name to verify the server's certificate for (default: host)
    std::string token;            ///< bearer token sent with every call
};

/// --tls-ca, --tls-client-cert, --tls-client-key, --tls-server-name, --token (and their
/// ROOMWISE_* variables; prefer ROOMWISE_TOKEN to --token, which `ps` shows).
void add_connection_flags(FlagParser& parser, ServerConnection* connection);

/// A channel to `address` with `args`: TLS when tls_ca is set (with the client certificate
/// when given), and `authorization: Bearer <token>` on every call when a token is set (a client
/// interceptor, so plaintext loopback channels carry it too). Errors name the file that cannot
/// be read or the flag that is missing.
absl::StatusOr<std::shared_ptr<grpc::Channel>> make_server_channel(
    const std::string& address, const ServerConnection& connection,
    grpc::ChannelArguments args = {});

}  // namespace roomwise::common
