#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "app/config.hpp"
#include "app/malloc_tuning.hpp"
#include "app/server_app.hpp"

extern char** environ;

int main(int argc, char** argv) {
    // Before anything allocates much: glibc's thread cache off (may re-execute this process).
    roomwise::app::run_without_thread_cache(argv);
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
    auto config = roomwise::app::parse_config(argc, argv, env);
    if (!config.ok()) {
        if (absl::IsNotFound(config.status())) {  // --help
            std::cout << config.status().message();
            return 0;
        }
        std::cerr << "roomwise-server: " << config.status().message() << "\n";
        return 2;
    }

    // Block the stop signals before any thread starts, then wait for them here.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

    auto app = roomwise::app::ServerApp::start(*config);
    if (!app.ok()) {
        spdlog::critical("roomwise-server failed to start: {}", std::string(app.status().message()));
        return 1;
    }
    int sig = 0;
    sigwait(&stop_signals, &sig);
    spdlog::info("signal {} received, shutting down", sig);
    (*app)->stop();
    spdlog::info("stopped");
    return 0;
}
