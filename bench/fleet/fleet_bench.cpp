// Whole-fleet benchmark on loopback: roomwise-server (embedded PostgreSQL, fast simulated clock),
// roomwise-sim with a workload and one `roomwise-agent --count N` process. The bench opens its
// own probe robot streams and times TaskRequest -> TaskGoal/NoTask round trips; baseline: the
// same probes before the agents start (same run). It samples the server's CPU and resident
// memory from /proc and scrapes /metrics. Everything it starts it stops.
// Usage: roomwise_bench_fleet [wall s, default 120] [robots, default 200]
//        [workload: execute tasks per simulated hour, default 60] [keep: keep the logs]
//    or: roomwise_bench_fleet [--seconds S | --minutes N] [--robots R] [--workload W] [--keep]
//        [--server-flag=--name=value ...]
//        [--speed X (simulated seconds per wall second, default 120)]
//        [--room-fraction F (roomwise-sim's share of task points in rooms; 0 for --minutes)]
// --minutes N is the soak: a sample every minute (RSS, CPU, pending tasks, simulated time) and a
// PASS/FAIL line on the growth of the server's resident memory over the last five minutes
// (<= 2 MiB), or BACKLOG when the pending tasks grew over that window: then the fleet fell behind
// its workload and the RSS growth is no verdict on the server's memory (fleet/soak_verdict.hpp).
#include <arpa/inet.h>
#include <fcntl.h>
#include <grpcpp/grpcpp.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "absl/time/time.h"
#include "fleet/soak_verdict.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "services/latency_histogram.hpp"
#include "world/world.hpp"

namespace {

namespace v1 = roomwise::v1;
using Steady = std::chrono::steady_clock;

constexpr const char* kGrpc = "127.0.0.1:51051";
constexpr const char* kSimListen = "127.0.0.1:51061";
constexpr int kHttpPort = 18081;
constexpr int kProbes = 20;
constexpr int kBaselineS = 20;
constexpr const char* kSoakRoomFraction = "0";  // --minutes without --room-fraction
constexpr double kLatencyTargetMs = 20.0;      // probe p99, 200 robots (issue 19)
constexpr double kGoalTargetMs = 25.0;         // TaskGoal answers' p99, 200 robots
constexpr double kLatencyTarget500Ms = 50.0;   // probe p99, 500 robots

pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

/// SIGTERM, wait up to `grace`, then SIGKILL the process group.
void stop(pid_t pid, std::chrono::seconds grace) {
    if (pid <= 0) return;
    kill(pid, SIGTERM);
    const auto until = Steady::now() + grace;
    while (Steady::now() < until) {
        int st = 0;
        if (waitpid(pid, &st, WNOHANG) == pid) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::fprintf(stderr, "pid %d did not stop in time, killing it\n", pid);
    kill(-pid, SIGKILL);
    waitpid(pid, nullptr, 0);
}

std::string http_get(int port, const std::string& path) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string out;
    if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
        const std::string req = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
        (void)!write(fd, req.data(), req.size());
        char buf[4096];
        ssize_t n;
        while ((n = read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
    }
    close(fd);
    return out;
}

/// Sum of the samples whose line starts with `prefix` (e.g. a metric with some labels fixed).
double metric_sum(const std::string& body, const std::string& prefix) {
    std::istringstream in(body);
    std::string line;
    double sum = 0.0;
    while (std::getline(in, line)) {
        if (line.rfind(prefix, 0) == 0) sum += std::atof(line.c_str() + line.rfind(' ') + 1);
    }
    return sum;
}

double metric(const std::string& body, const std::string& name) {
    std::istringstream in(body);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(name + " ", 0) == 0) return std::atof(line.c_str() + name.size() + 1);
    }
    return -1.0;
}

/// Execute tasks by status: all of them, and those that ended (ran to completion, error,
/// canceled).
struct ExecuteCounts {
    double total = 0, ended = 0;
};

ExecuteCounts execute_counts(const std::string& body) {
    std::istringstream in(body);
    std::string line;
    ExecuteCounts c;
    while (std::getline(in, line)) {
        if (line.rfind("roomwise_tasks{", 0) != 0 ||
            line.find("type=\"Execute\"") == std::string::npos) {
            continue;
        }
        const double n = std::atof(line.c_str() + line.rfind(' ') + 1);
        c.total += n;
        if (line.find("status=\"Pending\"") == std::string::npos &&
            line.find("status=\"Running\"") == std::string::npos) {
            c.ended += n;
        }
    }
    return c;
}

/// The server's simulated clock (GET /v1/clock): time = epoch + speed * (wall - wall_anchor).
struct SimClock {
    bool known = false;
    absl::Time epoch, wall_anchor;
    double speed = 1.0;

    /// "Mon 09:12" at wall time `wall`, or "?" when the clock could not be read.
    [[nodiscard]] std::string at(absl::Time wall) const {
        if (!known) return "?";
        return absl::FormatTime("%a %H:%M", epoch + speed * (wall - wall_anchor),
                                absl::UTCTimeZone());
    }
};

/// The string value of `"key":"..."` in a flat JSON object, or empty.
std::string json_string(const std::string& body, const std::string& key) {
    const std::string k = "\"" + key + "\":\"";
    const auto at = body.find(k);
    if (at == std::string::npos) return "";
    const auto end = body.find('"', at + k.size());
    return end == std::string::npos ? "" : body.substr(at + k.size(), end - at - k.size());
}

SimClock sim_clock(int port) {
    const std::string body = http_get(port, "/v1/clock");
    SimClock c;
    std::string err;
    const auto speed_at = body.find("\"speed\":");
    c.known = absl::ParseTime(absl::RFC3339_full, json_string(body, "epoch"), &c.epoch, &err) &&
              absl::ParseTime(absl::RFC3339_full, json_string(body, "wallAnchor"),
                              &c.wall_anchor, &err) &&
              speed_at != std::string::npos;
    if (c.known) c.speed = std::atof(body.c_str() + speed_at + 8);
    return c;
}

/// The buckets of one series of a Prometheus histogram: (le seconds, cumulative count), +Inf
/// last (as 1e9).
std::vector<std::pair<double, double>> histogram_buckets(const std::string& body,
                                                         const std::string& name,
                                                         const std::string& labels) {
    std::istringstream in(body);
    std::string line;
    std::vector<std::pair<double, double>> buckets;
    const std::string prefix = name + "_bucket{" + labels + "le=\"";
    while (std::getline(in, line)) {
        if (line.rfind(prefix, 0) != 0) continue;
        const auto q_end = line.find('"', prefix.size());
        const std::string le = line.substr(prefix.size(), q_end - prefix.size());
        const double bound = le == "+Inf" ? 1e9 : std::atof(le.c_str());
        buckets.emplace_back(bound, std::atof(line.c_str() + line.rfind(' ') + 1));
    }
    return buckets;
}

/// One histogram series between two scrapes: how many, mean, p50 and p99 (interpolated inside
/// the bucket, services::bucket_quantile), ms.
struct StageFigures {
    double n = 0, mean_ms = -1, p50_ms = -1, p99_ms = -1;
};

StageFigures histogram_between(const std::string& from, const std::string& to,
                               const std::string& name, const std::string& labels) {
    const auto a = histogram_buckets(from, name, labels);
    const auto b = histogram_buckets(to, name, labels);
    StageFigures f;
    if (b.empty()) return f;
    std::vector<double> bounds, cum;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {  // all but +Inf
        bounds.push_back(b[i].first);
        cum.push_back(b[i].second - (i < a.size() ? a[i].second : 0.0));
    }
    f.n = b.back().second - (a.empty() ? 0.0 : a.back().second);
    const std::string plain = labels.empty() ? "" : "{" + labels.substr(0, labels.size() - 1) + "}";
    const double sum = metric(to, name + "_sum" + plain) - std::max(0.0, metric(from, name + "_sum" + plain));
    if (f.n <= 0) return f;
    f.mean_ms = 1e3 * sum / f.n;
    f.p50_ms = 1e3 * roomwise::services::bucket_quantile(bounds, cum, f.n, 0.5);
    f.p99_ms = 1e3 * roomwise::services::bucket_quantile(bounds, cum, f.n, 0.99);
    return f;
}

struct ProcSample {
    double cpu_s = 0.0;  ///< utime + stime
    double rss_mib = 0.0;
    int threads = 0;
};

ProcSample proc_sample(pid_t pid) {
    ProcSample s;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string all((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto rp = all.rfind(')');
    if (rp != std::string::npos) {
        std::istringstream in(all.substr(rp + 2));
        std::string f;
        std::vector<std::string> fields;
        while (in >> f) fields.push_back(f);
        // fields[0] is field 3 (state); utime is field 14, stime 15.
        if (fields.size() > 13) {
            s.cpu_s = (std::atof(fields[11].c_str()) + std::atof(fields[12].c_str())) /
                      static_cast<double>(sysconf(_SC_CLK_TCK));
        }
    }
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) s.rss_mib = std::atof(line.c_str() + 6) / 1024.0;
        if (line.rfind("Threads:", 0) == 0) s.threads = std::atoi(line.c_str() + 8);
    }
    return s;
}

/// utime + stime of `pid` and all its descendants (e.g. the embedded postmaster's backends),
/// seconds; processes that exited are no longer counted.
double tree_cpu_s(pid_t root) {
    std::vector<std::pair<pid_t, pid_t>> procs;  // (pid, ppid)
    std::vector<std::pair<pid_t, double>> cpu;
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
        std::ifstream stat(e.path() / "stat");
        std::string all((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
        const auto rp = all.rfind(')');
        if (rp == std::string::npos) continue;
        std::istringstream in(all.substr(rp + 2));
        std::vector<std::string> f;
        std::string x;
        while (in >> x) f.push_back(x);
        if (f.size() < 13) continue;
        const pid_t pid = std::atoi(name.c_str());
        procs.emplace_back(pid, std::atoi(f[1].c_str()));
        cpu.emplace_back(pid, (std::atof(f[11].c_str()) + std::atof(f[12].c_str())) /
                                  static_cast<double>(sysconf(_SC_CLK_TCK)));
    }
    std::vector<pid_t> tree{root};
    for (std::size_t i = 0; i < tree.size(); ++i) {
        for (const auto& [pid, ppid] : procs) {
            if (ppid == tree[i]) tree.push_back(pid);
        }
    }
    double sum = 0.0;
    for (const auto& [pid, s] : cpu) {
        if (std::find(tree.begin(), tree.end(), pid) != tree.end()) sum += s;
    }
    return sum;
}

/// The value of `name` in the environment `pid` runs with (/proc/<pid>/environ), or "unset".
std::string environment_value(pid_t pid, const std::string& name) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/environ");
    std::string entry;
    while (std::getline(in, entry, '\0')) {
        if (entry.rfind(name + "=", 0) == 0) return entry.substr(name.size() + 1);
    }
    return "unset";
}

/// The embedded cluster's postmaster pid (first line of postmaster.pid), or -1.
pid_t postmaster_pid(const std::filesystem::path& pgdata) {
    std::ifstream in(pgdata / "postmaster.pid");
    pid_t pid = -1;
    in >> pid;
    return in ? pid : -1;
}

/// Busy and total jiffies of the whole machine (/proc/stat, first line).
std::pair<double, double> machine_jiffies() {
    std::ifstream in("/proc/stat");
    std::string cpu;
    in >> cpu;
    double v[8] = {};
    for (double& x : v) in >> x;
    const double idle = v[3] + v[4];
    double total = 0.0;
    for (double x : v) total += x;
    return {total - idle, total};
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

/// Latencies of one phase, shared by the probe threads.
struct Phase {
    std::mutex mu;
    std::vector<double> ms;
    std::vector<double> goal_ms;     ///< answers that were a TaskGoal (a claim and a plan)
    std::vector<double> no_task_ms;  ///< answers that were a NoTask
    long goals = 0;
    long no_task = 0;
};

/// One probe robot: Hello at a door's sensing point (a free corridor cell), then a TaskRequest
/// every `period`; a goal is released at once with a failed result so the queue stays put.
void probe(int index, roomwise::domain::Point2 at, std::atomic<Phase*>& phase,
           std::atomic<bool>& stop_flag) {
    auto channel = grpc::CreateChannel(kGrpc, grpc::InsecureChannelCredentials());
    auto stub = v1::RobotLink::NewStub(channel);
    grpc::ClientContext ctx;
    auto stream = stub->Connect(&ctx);
    std::uint64_t seq = 0;
    v1::RobotMessage hello;
    hello.set_seq(++seq);
    hello.mutable_hello()->set_robot_id("probe-" + std::to_string(index));
    hello.mutable_hello()->set_battery(80.0);
    hello.mutable_hello()->mutable_pose()->set_x(at.x_m);
    hello.mutable_hello()->mutable_pose()->set_y(at.y_m);
    hello.mutable_hello()->set_agent_version("bench-probe");
    v1::ServerMessage in;
    if (!stream->Write(hello) || !stream->Read(&in)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(25 * index));  // spread the probes
    while (!stop_flag.load()) {
        v1::RobotMessage req;
        req.set_seq(++seq);
        req.mutable_task_request()->set_battery(80.0);
        req.mutable_task_request()->set_robot_id("probe-" + std::to_string(index));
        req.mutable_task_request()->mutable_pose()->set_x(at.x_m);
        req.mutable_task_request()->mutable_pose()->set_y(at.y_m);
        const auto t0 = Steady::now();
        if (!stream->Write(req)) return;
        bool answered = false;
        while (!answered) {
            if (!stream->Read(&in)) return;
            // The answer to this request, not a nudge to idle robots or an older answer.
            answered = (in.has_goal() && in.goal().reply_to_seq() == req.seq()) ||
                       (in.has_no_task() && in.no_task().reply_to_seq() == req.seq());
        }
        const double ms = std::chrono::duration<double, std::milli>(Steady::now() - t0).count();
        if (Phase* p = phase.load(); p != nullptr) {
            std::lock_guard lock(p->mu);
            p->ms.push_back(ms);
            (in.has_goal() ? p->goal_ms : p->no_task_ms).push_back(ms);
            (in.has_goal() ? p->goals : p->no_task) += 1;
        }
        if (in.has_goal()) {
            v1::RobotMessage res;
            res.set_seq(++seq);
            auto* r = res.mutable_result();
            for (auto id : in.goal().task_ids()) r->add_task_ids(id);
            r->set_type(in.goal().type());
            r->set_succeeded(false);
            r->set_description("bench probe release");
            r->set_attempt_token(in.goal().attempt_token());
            r->set_battery(80.0);
            r->mutable_pose()->set_x(at.x_m);
            r->mutable_pose()->set_y(at.y_m);
            if (!stream->Write(res)) return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    stream->WritesDone();
    ctx.TryCancel();
}

/// What to run: positional (wall s, robots, workload, keep) as before, or flags.
struct Options {
    int run_s = 120;
    int robots = 200;
    std::string workload = "60";  // execute tasks per simulated hour
    std::string speed = "120";    // simulated seconds per wall second
    std::string room_fraction;    // roomwise-sim --room-fraction; empty: the simulator's default
    bool keep_logs = false;
    bool soak = false;            // --minutes: a sample a minute and the RSS verdict
    std::vector<std::string> server_flags;
};

bool parse_options(int argc, char** argv, Options& o) {
    int positional = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&](const char* flag) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", flag);
                return nullptr;
            }
            return argv[++i];
        };
        if (a == "--minutes" || a == "--seconds" || a == "--robots" || a == "--workload" ||
            a == "--speed" || a == "--room-fraction") {
            const char* v = value(a.c_str());
            if (v == nullptr) return false;
            if (a == "--minutes") {
                o.run_s = 60 * std::atoi(v);
                o.soak = true;
            } else if (a == "--seconds") {
                o.run_s = std::atoi(v);
            } else if (a == "--robots") {
                o.robots = std::atoi(v);
            } else if (a == "--speed") {
                o.speed = v;
            } else if (a == "--room-fraction") {
                o.room_fraction = v;
            } else {
                o.workload = v;
            }
        } else if (a == "--keep" || a == "keep") {
            o.keep_logs = true;
        } else if (a.rfind("--server-flag=", 0) == 0) {
            o.server_flags.push_back(a.substr(std::string("--server-flag=").size()));
        } else if (!a.empty() && std::isdigit(static_cast<unsigned char>(a[0])) && positional < 3) {
            if (positional == 0) o.run_s = std::atoi(a.c_str());
            if (positional == 1) o.robots = std::atoi(a.c_str());
            if (positional == 2) o.workload = a;
            ++positional;
        } else {
            std::fprintf(stderr,
                         "usage: roomwise_bench_fleet [wall s] [robots] [workload/h] [keep]\n"
                         "       roomwise_bench_fleet [--seconds S | --minutes N] [--robots R] "
                         "[--workload W] [--speed X] [--room-fraction F] [--keep] "
                         "[--server-flag=--name=value ...]\n"
                         "unknown argument '%s'\n",
                         a.c_str());
            return false;
        }
    }
    if (o.run_s < 10 || o.robots < 1) {
        std::fprintf(stderr, "need at least 10 s and 1 robot (got %d s, %d robots)\n", o.run_s,
                     o.robots);
        return false;
    }
    if (o.soak && o.room_fraction.empty()) {
        // Ten wall minutes at 120x are 20 simulated hours, into the night: rooms shut, their
        // tasks wait for the morning and the queue (not the server) grows. The soak's tasks are
        // in the corridor, which the fleet can serve day and night (docs/benchmarks.md, soak).
        o.room_fraction = kSoakRoomFraction;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    if (!parse_options(argc, argv, opt)) return 2;
    const int run_s = opt.run_s;
    const int robots = opt.robots;
    const std::string& workload = opt.workload;
    const bool keep_logs = opt.keep_logs;
    const int sample_every_s = opt.soak ? 60 : 10;
    auto world = roomwise::world::load_world(ROOMWISE_OFFICE_BUILDING);
    if (!world.ok()) {
        std::fprintf(stderr, "%s\n", std::string(world.status().message()).c_str());
        return 1;
    }
    const auto root = std::filesystem::temp_directory_path() /
                      ("roomwise-bench-fleet-" + std::to_string(getpid()));
    std::filesystem::create_directories(root);
    std::filesystem::permissions(root, std::filesystem::perms::all,
                                 std::filesystem::perm_options::replace);

    std::vector<std::string> server_args{
        ROOMWISE_SERVER_BIN, "--grpc-listen", kGrpc, "--http-listen",
        "127.0.0.1:" + std::to_string(kHttpPort), "--data-dir", (root / "var").string(),
        "--embedded-pg-port", "54391", "--speed", opt.speed, "--log-level", "warn"};
    server_args.insert(server_args.end(), opt.server_flags.begin(), opt.server_flags.end());
    const pid_t server = spawn(server_args, root / "server.log");
    bool up = false;
    for (int i = 0; i < 600 && !up; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        up = metric(http_get(kHttpPort, "/metrics"), "roomwise_connected_robots") >= 0;
    }
    if (!up) {
        std::fprintf(stderr, "server did not come up; see %s\n", (root / "server.log").c_str());
        stop(server, std::chrono::seconds(15));
        return 1;
    }
    const ProcSample s_start = proc_sample(server);
    const SimClock clock = sim_clock(kHttpPort);
    const std::string server_tunables = environment_value(server, "GLIBC_TUNABLES");
    std::vector<std::string> sim_args{ROOMWISE_SIM_BIN, "--server", kGrpc, "--listen", kSimListen,
                                      "--schedule", ROOMWISE_DOOR_SCHEDULE, "--workload-rate",
                                      workload, "--log-level", "warn"};
    if (!opt.room_fraction.empty()) {
        sim_args.insert(sim_args.end(), {"--room-fraction", opt.room_fraction});
    }
    const pid_t sim = spawn(sim_args, root / "sim.log");
    std::this_thread::sleep_for(std::chrono::seconds(2));
    if (waitpid(sim, nullptr, WNOHANG) == sim) {
        std::fprintf(stderr, "roomwise-sim exited; see %s\n", (root / "sim.log").c_str());
        stop(server, std::chrono::seconds(30));
        return 1;
    }

    std::atomic<bool> stop_flag{false};
    std::atomic<Phase*> phase{nullptr};
    Phase baseline;
    Phase loaded;
    std::vector<std::thread> probes;
    for (int i = 0; i < kProbes; ++i) {
        const auto& d =
            world->building.doors[static_cast<std::size_t>(i) % world->building.doors.size()];
        probes.emplace_back(probe, i, d.position, std::ref(phase), std::ref(stop_flag));
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
    phase = &baseline;
    std::this_thread::sleep_for(std::chrono::seconds(kBaselineS));
    phase = nullptr;

    const pid_t agent = spawn({ROOMWISE_AGENT_BIN, "--server", kGrpc, "--sim", kSimListen,
                               "--count", std::to_string(robots), "--log-level", "warn"},
                              root / "agent.log");
    // Let the streams open: 5 s at least, then until every agent is connected (at most 60 s;
    // 500 agents take longer than 200).
    const auto agents_from = Steady::now();
    std::this_thread::sleep_for(std::chrono::seconds(5));
    double connected = 0;
    while (Steady::now() - agents_from < std::chrono::seconds(60)) {
        connected = metric(http_get(kHttpPort, "/metrics"), "roomwise_connected_robots");
        if (connected >= robots + kProbes) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    std::printf("agents: %.0f of %d robot streams open after %.1f s\n", connected - kProbes,
                robots,
                std::chrono::duration<double>(Steady::now() - agents_from).count());
    const pid_t postmaster = postmaster_pid(root / "var" / "pgdata");
    struct CpuMark {
        double server, postgres, agents, sim, bench;
        std::pair<double, double> machine;
    };
    // The server and the bench alone (their children are counted apart), the agents and the
    // simulator alone (no children), the postmaster with all its backends.
    const auto cpu_mark = [&] {
        return CpuMark{proc_sample(server).cpu_s,
                       postmaster > 0 ? tree_cpu_s(postmaster) : 0.0,
                       proc_sample(agent).cpu_s,
                       proc_sample(sim).cpu_s,
                       proc_sample(getpid()).cpu_s,
                       machine_jiffies()};
    };
    const CpuMark cpu_from = cpu_mark();
    phase = &loaded;
    struct Row {
        double t_s;
        ProcSample p;
        double measurements;
        double robots;
        double pending;
        ExecuteCounts execute;
    };
    std::vector<Row> rows;
    std::string first_metrics;
    std::string last_metrics;
    // The header first and every sample as it is taken, so a soak shows its progress.
    std::printf(
        "Fleet benchmark: roomwise-server --speed %s (embedded PostgreSQL), roomwise-sim "
        "--workload-rate %s, roomwise-agent --count %d (one process), %d probe streams, %d s "
        "loaded%s\n",
        opt.speed.c_str(), workload.c_str(), robots, kProbes, run_s, opt.soak ? " (soak: a sample a minute)" : "");
    if (!opt.room_fraction.empty()) {
        std::printf("roomwise-sim --room-fraction %s%s\n", opt.room_fraction.c_str(),
                    opt.soak && opt.room_fraction == kSoakRoomFraction
                        ? " (the soak's default: every task in the corridor, so no task waits "
                          "for a room shut at night and the fleet can keep up)"
                        : "");
    }
    for (const auto& f : opt.server_flags) std::printf("extra server flag: %s\n", f.c_str());
    // The server turns glibc's per-thread malloc cache off (app/malloc_tuning.hpp).
    std::printf("server GLIBC_TUNABLES: %s\n", server_tunables.c_str());
    // pending: tasks of any kind waiting; submitted / ended: execute tasks (the workload)
    // submitted and ended (completed, failed or canceled) in the interval; sim time: the
    // server's simulated clock (rooms shut at night, so their tasks wait until morning).
    std::printf("\n%-10s %10s %10s %10s %14s %14s %10s %10s %10s %8s %12s\n", "t (s)", "sim time",
                "CPU (s)", "RSS (MiB)", "CPU % (interval)", "measurements", "streams", "pending",
                "submitted", "ended", "agents CPU %");
    std::printf("%-10s %10s %10.2f %10.1f %14s %14s %10s %10s %10s %8s %12s\n", "ready", "-",
                s_start.cpu_s, s_start.rss_mib, "-", "-", "-", "-", "-", "-", "-");
    std::fflush(stdout);
    const auto t0 = Steady::now();
    double agent_cpu_prev = proc_sample(agent).cpu_s;
    for (int t = 0; t <= run_s; t += sample_every_s) {
        if (t > 0) std::this_thread::sleep_until(t0 + std::chrono::seconds(t));
        const auto body = http_get(kHttpPort, "/metrics");
        if (t == 0) first_metrics = body;
        last_metrics = body;
        rows.push_back({static_cast<double>(t), proc_sample(server),
                        metric(body, "roomwise_measurements_ingested_total"),
                        metric(body, "roomwise_connected_robots"),
                        metric_sum(body, "roomwise_tasks{status=\"Pending\""),
                        execute_counts(body)});
        const auto& r = rows.back();
        const double agent_cpu = proc_sample(agent).cpu_s;
        const double dt = rows.size() > 1 ? r.t_s - rows[rows.size() - 2].t_s : 0.0;
        const double pct = dt > 0 ? 100.0 * (r.p.cpu_s - rows[rows.size() - 2].p.cpu_s) / dt : 0.0;
        const double agent_pct = dt > 0 ? 100.0 * (agent_cpu - agent_cpu_prev) / dt : 0.0;
        agent_cpu_prev = agent_cpu;
        const auto* before = rows.size() > 1 ? &rows[rows.size() - 2] : nullptr;
        const std::string submitted =
            before ? std::to_string(static_cast<long>(r.execute.total - before->execute.total)) : "-";
        const std::string ended =
            before ? std::to_string(static_cast<long>(r.execute.ended - before->execute.ended)) : "-";
        std::printf("%-10.0f %10s %10.2f %10.1f %14.0f %14.0f %10.0f %10.0f %10s %8s %12.0f\n",
                    r.t_s, clock.at(absl::Now()).c_str(), r.p.cpu_s, r.p.rss_mib, pct,
                    r.measurements, r.robots, r.pending, submitted.c_str(), ended.c_str(),
                    agent_pct);
        std::fflush(stdout);
    }
    const CpuMark cpu_to = cpu_mark();
    const int agent_threads = proc_sample(agent).threads;
    phase = nullptr;
    stop_flag = true;
    for (auto& t : probes) t.join();
    stop(agent, std::chrono::seconds(15));
    stop(sim, std::chrono::seconds(10));
    stop(server, std::chrono::seconds(30));

    const auto& first = rows.front();
    const auto& mid = rows[rows.size() / 2];
    const auto& last = rows.back();
    const double span_s = last.t_s - first.t_s;
    const double cpu_pct = 100.0 * (last.p.cpu_s - first.p.cpu_s) / span_s;
    const double meas_rate = (last.measurements - first.measurements) / span_s;
    const double growth = last.p.rss_mib - mid.p.rss_mib;
    // The probe targets of issue 19: p99 <= 20 ms at 200 robots (TaskGoal answers <= 25 ms),
    // <= 50 ms at 500; other fleet sizes have none.
    const double probe_target = robots == 200 ? kLatencyTargetMs
                                : robots == 500 ? kLatencyTarget500Ms
                                                : -1.0;
    const auto verdict = [](double value, double target) {
        return target < 0 ? "" : value <= target ? "PASS" : "MISS";
    };
    const auto target_text = [](double target) {
        return target < 0 ? std::string("-") : "<= " + std::to_string(static_cast<int>(target));
    };
    std::printf("\nProbe round trips (bench's own robot streams, measured by the bench):\n");
    std::printf("%-52s %10s %10s %10s %8s %6s\n", "row", "n", "p50 ms", "p99 ms", "target", "");
    std::printf("%-52s %10zu %10.2f %10.2f %8s %6s\n",
                "baseline: probe TaskRequest->answer, no agents", baseline.ms.size(),
                percentile(baseline.ms, 0.5), percentile(baseline.ms, 0.99), "-", "");
    char row[80];
    std::snprintf(row, sizeof row, "probe TaskRequest->answer, %d agents", robots);
    const double p99 = percentile(loaded.ms, 0.99);
    std::printf("%-52s %10zu %10.2f %10.2f %8s %6s\n", row, loaded.ms.size(),
                percentile(loaded.ms, 0.5), p99, target_text(probe_target).c_str(),
                verdict(p99, probe_target));
    const double goal_target = robots == 200 ? kGoalTargetMs : -1.0;
    const double goal_p99 = percentile(loaded.goal_ms, 0.99);
    std::printf("%-52s %10zu %10.2f %10.2f %8s %6s\n", "  of which answered with a TaskGoal",
                loaded.goal_ms.size(), percentile(loaded.goal_ms, 0.5), goal_p99,
                target_text(goal_target).c_str(),
                loaded.goal_ms.empty() ? "" : verdict(goal_p99, goal_target));
    std::printf("%-52s %10zu %10.2f %10.2f %8s %6s\n", "  of which answered with a NoTask",
                loaded.no_task_ms.size(), percentile(loaded.no_task_ms, 0.5),
                percentile(loaded.no_task_ms, 0.99), "-", "");
    std::printf(
        "\nServer side, every robot's request and each dispatcher stage, loaded phase only "
        "(/metrics histograms, difference of the scrapes at t=0 and t=%d s; p50/p99 interpolated "
        "inside buckets <= 1.28x apart):\n",
        run_s);
    std::printf("%-52s %10s %10s %10s %10s\n", "row", "n", "mean ms", "p50 ms", "p99 ms");
    {
        const auto all = histogram_between(first_metrics, last_metrics,
                                           "roomwise_task_request_seconds", "");
        std::printf("%-52s %10.0f %10.3f %10.3f %10.3f\n", "every robot's task request", all.n,
                    all.mean_ms, all.p50_ms, all.p99_ms);
    }
    for (const char* stage : {"snapshot", "decide", "claim", "plan"}) {
        const std::string labels = std::string("stage=\"") + stage + "\",";
        const auto f = histogram_between(first_metrics, last_metrics,
                                         "roomwise_task_request_stage_seconds", labels);
        std::printf("%-52s %10.0f %10.3f %10.3f %10.3f\n", (std::string("  stage ") + stage).c_str(),
                    f.n, f.mean_ms, f.p50_ms, f.p99_ms);
    }
    std::printf("\n%-52s %10s %9.1fx\n", "probe p99 ratio loaded / baseline", "",
                p99 / std::max(1e-9, percentile(baseline.ms, 0.99)));
    std::printf(
        "(probe answers with agents: %ld goals, %ld no-task; baseline: %ld goals, %ld no-task)\n",
        loaded.goals, loaded.no_task, baseline.goals, baseline.no_task);
    std::printf(
        "server CPU over the run: %.0f %% of one core (server process only, not PostgreSQL)\n",
        cpu_pct);
    {
        const double wall = span_s;
        const auto pct = [&](double a, double b) { return 100.0 * (b - a) / wall; };
        const double busy = cpu_to.machine.first - cpu_from.machine.first;
        const double total = cpu_to.machine.second - cpu_from.machine.second;
        std::printf(
            "CPU during the loaded phase, %% of one core: server %.0f, PostgreSQL %.0f, agents %.0f, "
            "simulator %.0f, bench probes %.0f; whole machine %.0f %% of %ld cores busy\n",
            pct(cpu_from.server, cpu_to.server), pct(cpu_from.postgres, cpu_to.postgres),
            pct(cpu_from.agents, cpu_to.agents), pct(cpu_from.sim, cpu_to.sim),
            pct(cpu_from.bench, cpu_to.bench), total > 0 ? 100.0 * busy / total : 0.0,
            sysconf(_SC_NPROCESSORS_ONLN));
        const double agents = pct(cpu_from.agents, cpu_to.agents);
        std::printf(
            "agent process: %.0f %% of one core for %d robots (%.2f %% per robot), %d threads%s\n",
            agents, robots, agents / robots, agent_threads,
            agents > 80.0 * static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN)) / 2.0
                ? "; it takes a large share of the machine: agents may lag behind their clock"
                : "");
    }
    std::printf("snapshots: %.0f loaded from the database, %.0f decisions on a shared one\n",
                metric(last_metrics, "roomwise_snapshot_loads_total"),
                metric(last_metrics, "roomwise_snapshot_shared_total"));
    std::printf(
        "measurements ingested: %.0f /s wall; streams at the last sample: %.0f "
        "(%d agents + %d probes)\n",
        meas_rate, last.robots, robots, kProbes);
    std::printf(
        "RSS start %.1f MiB, middle %.1f MiB, end %.1f MiB; growth middle->end %.1f MiB "
        "(bounded if small vs. start->middle %.1f MiB)\n",
        first.p.rss_mib, mid.p.rss_mib, last.p.rss_mib, growth, mid.p.rss_mib - first.p.rss_mib);
    std::printf(
        "execute tasks over the loaded phase: %.0f submitted, %.0f ended; pending (all kinds) "
        "%.0f -> %.0f\n",
        last.execute.total - first.execute.total, last.execute.ended - first.execute.ended,
        first.pending, last.pending);
    auto soak_outcome = roomwise::bench::SoakOutcome::kPass;
    if (opt.soak) {
        std::vector<roomwise::bench::SoakSample> samples;
        for (const auto& r : rows) samples.push_back({r.t_s, r.p.rss_mib, r.pending});
        const auto v = roomwise::bench::soak_verdict(samples);
        soak_outcome = v.outcome;
        std::printf("%s\n", roomwise::bench::soak_line(v).c_str());
    }
    std::printf("logs: %s (%s)\n", root.c_str(), keep_logs ? "kept" : "removed on success");
    std::error_code ec;
    bool leftovers = std::filesystem::exists(root / "var" / "pgdata" / "postmaster.pid");
    if (leftovers) {
        std::printf("WARNING: embedded PostgreSQL still has a postmaster.pid; keeping %s\n",
                    root.c_str());
    } else if (keep_logs) {
        std::filesystem::remove_all(root / "var", ec);
    } else {
        std::filesystem::remove_all(root, ec);
    }
    if (leftovers) return 1;
    switch (soak_outcome) {
        case roomwise::bench::SoakOutcome::kFail:
            return 3;
        case roomwise::bench::SoakOutcome::kBacklog:
            return 4;
        case roomwise::bench::SoakOutcome::kPass:
            break;
    }
    return 0;
}
