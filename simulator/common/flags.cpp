#include "common/flags.hpp"

#include <cctype>
#include <cstdlib>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace roomwise::common {

void FlagParser::add(const std::string& name, std::string* target, const std::string& help) {
    flags_.push_back({name, help, *target, false, [target](const std::string& v) {
                          *target = v;
                          return absl::OkStatus();
                      }});
}

void FlagParser::add(const std::string& name, double* target, const std::string& help) {
    flags_.push_back({name, help, absl::StrCat(*target), false,
                      [target, name](const std::string& v) {
                          if (!absl::SimpleAtod(v, target)) {
                              return absl::InvalidArgumentError(
                                  absl::StrCat("--", name, ": not a number: '", v, "'"));
                          }
                          return absl::OkStatus();
                      }});
}

void FlagParser::add(const std::string& name, int* target, const std::string& help) {
    flags_.push_back({name, help, absl::StrCat(*target), false,
                      [target, name](const std::string& v) {
                          if (!absl::SimpleAtoi(v, target)) {
                              return absl::InvalidArgumentError(
                                  absl::StrCat("--", name, ": not an integer: '", v, "'"));
                          }
                          return absl::OkStatus();
                      }});
}

void FlagParser::add(const std::string& name, bool* target, const std::string& help) {
    flags_.push_back({name, help, *target ? "true" : "false", true,
                      [target, name](const std::string& v) {
                          if (!absl::SimpleAtob(v, target)) {
                              return absl::InvalidArgumentError(
                                  absl::StrCat("--", name, ": not a boolean: '", v, "'"));
                          }
                          return absl::OkStatus();
                      }});
}

std::string FlagParser::env_name(const std::string& name) {
    std::string out = "ROOMWISE_";
    for (char c : name) {
        out += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

absl::Status FlagParser::parse(int argc, char** argv) {
    for (auto& f : flags_) {
        if (const char* v = std::getenv(env_name(f.name).c_str()); v != nullptr && *v != '\0') {
            if (auto s = f.set(v); !s.ok()) {
                return absl::InvalidArgumentError(
                    absl::StrCat("environment ", env_name(f.name), ": ", s.message()));
            }
        }
    }
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            help_ = true;
            continue;
        }
        if (arg.rfind("--", 0) != 0) {
            return absl::InvalidArgumentError(absl::StrCat("unexpected argument '", arg, "'"));
        }
        std::string name = arg.substr(2);
        std::string value;
        bool has_value = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
            has_value = true;
        }
        Flag* flag = nullptr;
        for (auto& f : flags_) {
            if (f.name == name) flag = &f;
        }
        if (flag == nullptr) {
            return absl::InvalidArgumentError(absl::StrCat("unknown flag --", name, "; see --help"));
        }
        if (!has_value) {
            if (flag->is_bool && (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)) {
                value = "true";
            } else if (i + 1 < argc) {
                value = argv[++i];
            } else {
                return absl::InvalidArgumentError(absl::StrCat("--", name, " needs a value"));
            }
        }
        if (auto s = flag->set(value); !s.ok()) return s;
    }
    return absl::OkStatus();
}

std::string FlagParser::usage() const {
    std::string out = absl::StrCat("Usage: ", program_, " [flags]\n");
    for (const auto& f : flags_) {
        absl::StrAppend(&out, "  --", f.name, "  ", f.help, " (env ", env_name(f.name),
                        ", default '", f.default_text, "')\n");
    }
    return out;
}

}  // namespace roomwise::common
