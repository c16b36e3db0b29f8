#include "db/embedded_postgres.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <thread>

#include "absl/status/status.h"
#include "db/connection.hpp"
#include "db/errors.hpp"

namespace roomwise::db {
namespace fs = std::filesystem;
namespace {

inline constexpr Statement kDatabaseExists{"database_exists",
                                           "SELECT 1 FROM pg_database WHERE datname = $1"};
inline constexpr const char* kRunuser = "/usr/sbin/runuser";
inline constexpr const char* kServiceUser = "postgres";
// sockaddr_un.sun_path is 108 bytes including the terminator.
inline constexpr std::size_t kMaxSocketPath = 107;

struct CommandResult {
    int exit_code = -1;
    std::string output;
};

bool running_as_root() { return geteuid() == 0; }

/// Runs `argv` (as the postgres user when we are root) and captures stdout+stderr. Inherited
/// descriptors are closed so a started postmaster does not hold our pipes or sockets.
CommandResult run(std::vector<std::string> argv) {
    if (running_as_root()) {
        argv.insert(argv.begin(), {kRunuser, "-u", kServiceUser, "--"});
    }
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return {-1, std::string("pipe: ") + std::strerror(errno)};
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return {-1, std::string("fork: ") + std::strerror(errno)};
    }
    if (pid == 0) {
        dup2(fds[1], STDOUT_FILENO);
        dup2(fds[1], STDERR_FILENO);
        const int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0) dup2(devnull, STDIN_FILENO);
        close_range(3, ~0U, 0);
        // The postgres user may not be able to read our working directory.
        if (chdir("/") != 0) _exit(126);
        std::vector<char*> args;
        for (auto& a : argv) args.push_back(a.data());
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    close(fds[1]);
    CommandResult r;
    char buf[4096];
    ssize_t n = 0;
    while ((n = read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR)) {
        if (n > 0) r.output.append(buf, static_cast<std::size_t>(n));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

std::string command_error(std::string_view what, const CommandResult& r) {
    std::string out = r.output;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return std::string(what) + " failed (exit " + std::to_string(r.exit_code) + "): " + out;
}

std::uint32_t fnv1a(std::string_view s) {
    std::uint32_t h = 2166136261u;
    for (unsigned char c : s) h = (h ^ c) * 16777619u;
    return h;
}

std::string url_encode(std::string_view s) {
    std::string out;
    for (unsigned char c : s) {
        if (std::isalnum(c) || c == '/' || c == '_' || c == '.' || c == '-') {
            out += static_cast<char>(c);
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

std::string conf_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

absl::Status chown_to_service_user(const fs::path& p) {
    if (!running_as_root()) return absl::OkStatus();
    const passwd* pw = getpwnam(kServiceUser);
    if (!pw) {
        return absl::FailedPreconditionError(
            "running as root but user 'postgres' does not exist; install postgresql-15 "
            "(apt-get install postgresql-15) or run as an unprivileged user");
    }
    if (chown(p.c_str(), pw->pw_uid, pw->pw_gid) != 0) {
        return absl::InternalError("chown " + p.string() + ": " + std::strerror(errno));
    }
    return absl::OkStatus();
}

/// When root, the postgres user must be able to walk down to the data directory.
absl::Status check_traversable(const fs::path& dir) {
    if (!running_as_root()) return absl::OkStatus();
    for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
        struct stat st {};
        if (stat(p.c_str(), &st) == 0 && (st.st_mode & S_IXOTH) == 0) {
            return absl::FailedPreconditionError(
                "the data directory " + dir.string() +
                " is not reachable by the 'postgres' user "
                "PostgreSQL runs as when the server runs as root: " +
                p.string() + " lacks o+x; run 'chmod o+x " + p.string() +
                "' or choose a data directory "
                "under /tmp or /var/lib");
        }
        if (p == p.root_path()) break;
    }
    return absl::OkStatus();
}

/// postmaster.pid lines: pid, data dir, start time, port, socket dir, ...
std::vector<std::string> read_lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}

}  // namespace

absl::StatusOr<fs::path> find_postgres_bin_dir(const std::optional<fs::path>& preferred) {
    auto has_binaries = [](const fs::path& d) {
        return fs::exists(d / "initdb") && fs::exists(d / "pg_ctl");
    };
    if (preferred) {
        if (has_binaries(*preferred)) return *preferred;
        return absl::NotFoundError("no initdb/pg_ctl in " + preferred->string() +
                                   "; install postgresql-15 (apt-get install postgresql-15)");
    }
    const fs::path debian15 = "/usr/lib/postgresql/15/bin";
    if (has_binaries(debian15)) return debian15;
    std::vector<std::pair<int, fs::path>> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/usr/lib/postgresql", ec)) {
        const auto name = e.path().filename().string();
        if (!name.empty() && std::all_of(name.begin(), name.end(), ::isdigit) &&
            has_binaries(e.path() / "bin")) {
            found.emplace_back(std::stoi(name), e.path() / "bin");
        }
    }
    if (found.empty()) {
        return absl::NotFoundError(
            "PostgreSQL server binaries not found under /usr/lib/postgresql/*/bin; install "
            "postgresql-15 (apt-get install postgresql-15), or point the server at an existing "
            "PostgreSQL with a database URL");
    }
    return std::max_element(found.begin(), found.end())->second;
}

EmbeddedPostgres::EmbeddedPostgres(EmbeddedPostgresConfig config, fs::path bin_dir)
    : config_(std::move(config)), bin_dir_(std::move(bin_dir)) {}

EmbeddedPostgres::~EmbeddedPostgres() { (void)stop(); }

absl::StatusOr<std::unique_ptr<EmbeddedPostgres>> EmbeddedPostgres::start(
    EmbeddedPostgresConfig config) {
    auto bin = find_postgres_bin_dir(config.bin_dir);
    if (!bin.ok()) return bin.status();
    config.data_dir = fs::absolute(config.data_dir).lexically_normal();
    if (config.port == 0)
        config.port = 20000 + static_cast<int>(fnv1a(config.data_dir.string()) % 20000);
    std::unique_ptr<EmbeddedPostgres> pg(new EmbeddedPostgres(std::move(config), *std::move(bin)));
    if (auto s = pg->init_and_start(); !s.ok()) return s;
    if (auto s = pg->create_database(); !s.ok()) return s;
    return pg;
}

absl::Status EmbeddedPostgres::init_and_start() {
    const fs::path& data = config_.data_dir;
    port_ = config_.port;
    std::error_code ec;
    if (auto s = check_traversable(data); !s.ok()) return s;
    fs::create_directories(data, ec);
    if (ec) return absl::InternalError("cannot create " + data.string() + ": " + ec.message());
    if (auto s = chown_to_service_user(data); !s.ok()) return s;
    fs::permissions(data, fs::perms::owner_all, fs::perm_options::replace, ec);

    const std::string pg_ctl = (bin_dir_ / "pg_ctl").string();
    // Already running (another process of ours, or we crashed and it survived)? Reuse it.
    auto status = run({pg_ctl, "status", "-D", data.string()});
    // A postmaster that is shutting down (line 8 of postmaster.pid says "stopping", e.g. a
    // server restarted right after a stop) cannot be reused: wait for it to exit, then start.
    for (auto waited = std::chrono::milliseconds(0);
         status.exit_code == 0 && waited < config_.start_timeout;
         waited += std::chrono::milliseconds(100)) {
        const auto lines = read_lines(data / "postmaster.pid");
        if (lines.size() < 8 || lines[7].find("stopping") == std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        status = run({pg_ctl, "status", "-D", data.string()});
    }
    if (status.exit_code == 0) {
        const auto lines = read_lines(data / "postmaster.pid");
        if (lines.size() >= 5) {
            port_ = std::stoi(lines[3]);
            socket_dir_ = lines[4];
            running_ = true;
            return absl::OkStatus();
        }
    }

    if (!fs::exists(data / "PG_VERSION")) {
        if (!fs::is_empty(data, ec)) {
            return absl::FailedPreconditionError("data directory " + data.string() +
                                                 " is not empty and holds no PostgreSQL cluster");
        }
        std::vector<std::string> argv = {(bin_dir_ / "initdb").string(),
                                         "-D",
                                         data.string(),
                                         "-U",
                                         config_.user,
                                         "--auth=trust",
                                         "-E",
                                         "UTF8",
                                         "--no-locale"};
        if (!config_.durable) argv.push_back("--no-sync");
        const auto r = run(argv);
        if (r.exit_code != 0) return absl::InternalError(command_error("initdb", r));
        std::ofstream conf(data / "postgresql.conf", std::ios::app);
        conf << "\n# Roomwise: settings rewritten at every start\ninclude_if_exists = "
                "'roomwise.conf'\n";
    }

    // The socket lives in the data directory unless that path is too long for a Unix socket.
    socket_dir_ = data;
    const std::string socket_name = ".s.PGSQL." + std::to_string(port_);
    if ((socket_dir_ / socket_name).string().size() > kMaxSocketPath) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "/tmp/roomwise-pg-%08x", fnv1a(data.string()));
        socket_dir_ = buf;
        fs::create_directories(socket_dir_, ec);
        if (auto s = chown_to_service_user(socket_dir_); !s.ok()) return s;
    }
    {
        const fs::path conf_path = data / "roomwise.conf";
        std::ofstream conf(conf_path, std::ios::trunc);
        conf << "listen_addresses = ''\n"
             << "unix_socket_directories = " << conf_quote(socket_dir_.string()) << "\n"
             << "port = " << port_ << "\n"
             << "fsync = " << (config_.durable ? "on" : "off") << "\n";
        if (!config_.durable) conf << "synchronous_commit = off\nfull_page_writes = off\n";
        conf.close();
        if (auto s = chown_to_service_user(conf_path); !s.ok()) return s;
    }

    // pg_ctl status said nothing runs, so a postmaster.pid left by a crash is stale; removing
    // it avoids the postmaster mistaking an unrelated process that reused the pid for itself.
    fs::remove(data / "postmaster.pid", ec);

    const auto r = run({pg_ctl, "start", "-w", "-t", std::to_string(config_.start_timeout.count()),
                        "-D", data.string(), "-l", (data / "server.log").string()});
    if (r.exit_code != 0) {
        return absl::InternalError(command_error("pg_ctl start", r) + " (see " +
                                   (data / "server.log").string() + ")");
    }
    running_ = true;
    return absl::OkStatus();
}

absl::Status EmbeddedPostgres::create_database() {
    try {
        auto conn = Connection::connect(connection_url("postgres"));
        if (!conn->exec(kDatabaseExists, config_.database).empty()) return absl::OkStatus();
    } catch (const std::exception& e) {
        return absl::UnavailableError(e.what());
    }
    // createdb takes the name as an argument, so no SQL is built from it here.
    const auto r = run({(bin_dir_ / "createdb").string(), "-h", socket_dir_.string(), "-p",
                        std::to_string(port_), "-U", config_.user, config_.database});
    if (r.exit_code != 0) return absl::InternalError(command_error("createdb", r));
    return absl::OkStatus();
}

absl::Status EmbeddedPostgres::stop() {
    if (!running_) return absl::OkStatus();
    running_ = false;
    const auto r = run({(bin_dir_ / "pg_ctl").string(), "stop", "-w", "-m", "fast", "-D",
                        config_.data_dir.string()});
    if (r.exit_code != 0) return absl::InternalError(command_error("pg_ctl stop", r));
    return absl::OkStatus();
}

std::string EmbeddedPostgres::connection_url() const { return connection_url(config_.database); }

std::string EmbeddedPostgres::connection_url(const std::string& database) const {
    return "postgresql:///" + url_encode(database) + "?host=" + url_encode(socket_dir_.string()) +
           "&port=" + std::to_string(port_) + "&user=" + url_encode(config_.user);
}

}  // namespace roomwise::db
