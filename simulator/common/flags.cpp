#include "common/flags.hpp"

#include <CLI/CLI.hpp>

#include <cctype>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace roomwise::common {

struct FlagParser::Impl {
    explicit Impl(std::string program) : app("", std::move(program)) {}
    CLI::App app;
    static CLI::Option* with_env(CLI::Option* option, const std::string& name,
                                 Environment environment);
};

FlagParser::FlagParser(std::string program, Environment environment)
    : impl_(std::make_unique<Impl>(std::move(program))), environment_(environment) {
    impl_->app.set_help_flag();  // --help is reported, not printed and exited on
    impl_->app.add_flag("-h,--help", help_, "print this help");
}

FlagParser::~FlagParser() = default;

namespace {

template <typename T>
CLI::Option* add_value(CLI::App& app, const std::string& name, T* target, const std::string& help) {
    return app.add_option("--" + name, *target, help)->capture_default_str();
}

}  // namespace

CLI::Option* FlagParser::Impl::with_env(CLI::Option* option, const std::string& name,
                                        Environment environment) {
    if (environment == Environment::kRead) option->envname(env_name(name));
    return option;
}

void FlagParser::add(const std::string& name, std::string* target, const std::string& help) {
    Impl::with_env(add_value(impl_->app, name, target, help), name, environment_);
}

void FlagParser::add(const std::string& name, double* target, const std::string& help) {
    Impl::with_env(add_value(impl_->app, name, target, help), name, environment_);
}

void FlagParser::add(const std::string& name, int* target, const std::string& help) {
    Impl::with_env(add_value(impl_->app, name, target, help), name, environment_);
}

void FlagParser::add(const std::string& name, long* target, const std::string& help) {
    Impl::with_env(add_value(impl_->app, name, target, help), name, environment_);
}

void FlagParser::add(const std::string& name, std::optional<double>* target,
                     const std::string& help) {
    Impl::with_env(impl_->app.add_option_function<double>(
                       "--" + name, [target](const double& v) { *target = v; }, help),
                   name, environment_);
}

void FlagParser::add(const std::string& name, bool* target, const std::string& help) {
    // expected(0, 1): `--name`, `--name=false` and `--name false` all work, as they always did.
    Impl::with_env(
        impl_->app.add_flag("--" + name, *target, help)->expected(0, 1)->capture_default_str(),
        name, environment_);
}

std::string FlagParser::env_name(const std::string& name) {
    std::string out = "ROOMWISE_";
    for (char c : name) {
        out += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

bool FlagParser::has(const std::string& name) const {
    if (name == "help") return false;
    try {
        (void)impl_->app.get_option("--" + name);
        return true;
    } catch (const CLI::OptionNotFound&) {
        return false;
    }
}

absl::Status FlagParser::parse(int argc, const char* const* argv) {
    try {
        impl_->app.parse(argc, argv);
    } catch (const CLI::ExtrasError&) {
        // CLI11 says "arguments were not expected"; name them as the unknown flags they are.
        return absl::InvalidArgumentError(
            absl::StrCat("unknown flag or argument: ", absl::StrJoin(impl_->app.remaining(), " "),
                         " (see --help)"));
    } catch (const CLI::ParseError& e) {
        return absl::InvalidArgumentError(e.what());
    }
    return absl::OkStatus();
}

std::string FlagParser::usage() const { return impl_->app.help(); }

}  // namespace roomwise::common
