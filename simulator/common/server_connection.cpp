#include "common/server_connection.hpp"

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/client_interceptor.h>

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace roomwise::common {
namespace {

absl::StatusOr<std::string> read_pem(const std::string& flag, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return absl::InvalidArgumentError(absl::StrCat("--", flag, ": cannot read '", path, "'"));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Adds the bearer token to the initial metadata of every call on the channel.
class BearerInterceptor final : public grpc::experimental::Interceptor {
public:
    explicit BearerInterceptor(const std::string& value) : value_(value) {}
    void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
        if (methods->QueryInterceptionHookPoint(
                grpc::experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
            methods->GetSendInitialMetadata()->insert({"authorization", value_});
        }
        methods->Proceed();
    }

private:
    const std::string& value_;
};

class BearerInterceptorFactory final
    : public grpc::experimental::ClientInterceptorFactoryInterface {
public:
    explicit BearerInterceptorFactory(std::string token) : value_("Bearer " + std::move(token)) {}
    grpc::experimental::Interceptor* CreateClientInterceptor(
        grpc::experimental::ClientRpcInfo*) override {
        return new BearerInterceptor(value_);
    }

private:
    std::string value_;  // outlives the interceptors: the channel owns the factory
};

}  // namespace

void add_connection_flags(FlagParser& parser, ServerConnection* c) {
    parser.add("tls-ca", &c->tls_ca, "PEM CA of the server's certificate: connect with TLS");
    parser.add("tls-client-cert", &c->tls_client_cert,
               "PEM client certificate (robots, when the server requires one)");
    parser.add("tls-client-key", &c->tls_client_key, "PEM key of --tls-client-cert");
    parser.add("tls-server-name", &c->tls_server_name,
               "name the server's certificate is checked for (default: the --server host)");
    parser.add("token", &c->token, "bearer token for the server (better: ROOMWISE_TOKEN)");
}

absl::StatusOr<std::shared_ptr<grpc::Channel>> make_server_channel(const std::string& address,
                                                                   const ServerConnection& c,
                                                                   grpc::ChannelArguments args) {
    std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
    if (c.tls_client_cert.empty() != c.tls_client_key.empty()) {
        return absl::InvalidArgumentError("--tls-client-cert and --tls-client-key go together");
    }
    if (c.tls_ca.empty() && !c.tls_client_cert.empty()) {
        return absl::InvalidArgumentError("--tls-client-cert needs --tls-ca (TLS)");
    }
    if (!c.tls_ca.empty()) {
        grpc::SslCredentialsOptions ssl;
        auto ca = read_pem("tls-ca", c.tls_ca);
        if (!ca.ok()) return ca.status();
        ssl.pem_root_certs = *ca;
        if (!c.tls_client_cert.empty()) {
            auto cert = read_pem("tls-client-cert", c.tls_client_cert);
            if (!cert.ok()) return cert.status();
            auto key = read_pem("tls-client-key", c.tls_client_key);
            if (!key.ok()) return key.status();
            ssl.pem_cert_chain = *cert;
            ssl.pem_private_key = *key;
        }
        creds = grpc::SslCredentials(ssl);
        if (!c.tls_server_name.empty()) args.SetSslTargetNameOverride(c.tls_server_name);
    }
    std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>>
        interceptors;
    if (!c.token.empty())
        interceptors.push_back(std::make_unique<BearerInterceptorFactory>(c.token));
    return grpc::experimental::CreateCustomChannelWithInterceptors(address, creds, args,
                                                                   std::move(interceptors));
}

}  // namespace roomwise::common
