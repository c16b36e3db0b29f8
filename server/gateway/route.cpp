#include "gateway/route.hpp"

namespace roomwise::gateway {
namespace {
std::vector<std::string_view> split(std::string_view path) {
    std::vector<std::string_view> out;
    size_t start = 0;
    while (start <= path.size()) {
        size_t slash = path.find('/', start);
        if (slash == std::string_view::npos) slash = path.size();
        out.push_back(path.substr(start, slash - start));
        start = slash + 1;
    }
    return out;
}
}  // namespace

std::optional<Route> Route::parse(std::string verb, std::string_view path_template) {
    if (path_template.empty() || path_template.front() != '/') return std::nullopt;
    Route r;
    r.verb_ = std::move(verb);
    r.template_ = std::string(path_template);
    std::string_view body = path_template.substr(1);
    // A custom verb follows the last segment after ':' (outside braces).
    if (auto colon = body.rfind(':'); colon != std::string_view::npos &&
                                      body.find('}', colon) == std::string_view::npos) {
        r.custom_verb_ = std::string(body.substr(colon + 1));
        body = body.substr(0, colon);
    }
    for (auto seg : split(body)) {
        if (seg.empty()) return std::nullopt;
        if (seg.front() == '{') {
            if (seg.back() != '}' || seg.size() < 3) return std::nullopt;
            auto name = std::string(seg.substr(1, seg.size() - 2));
            if (name.find('=') != std::string::npos) return std::nullopt;  // unsupported
            r.segments_.push_back({true, name});
            r.variables_.push_back(name);
        } else {
            r.segments_.push_back({false, std::string(seg)});
        }
    }
    return r;
}

std::optional<std::map<std::string, std::string>> Route::match(std::string_view path) const {
    if (path.empty() || path.front() != '/') return std::nullopt;
    std::string_view body = path.substr(1);
    if (!custom_verb_.empty()) {
        auto colon = body.rfind(':');
        if (colon == std::string_view::npos || body.substr(colon + 1) != custom_verb_) {
            return std::nullopt;
        }
        body = body.substr(0, colon);
    } else if (body.find(':') != std::string_view::npos) {
        return std::nullopt;
    }
    auto parts = split(body);
    if (parts.size() != segments_.size()) return std::nullopt;
    std::map<std::string, std::string> vars;
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty()) return std::nullopt;
        if (segments_[i].variable) {
            vars[segments_[i].text] = std::string(parts[i]);
        } else if (parts[i] != segments_[i].text) {
            return std::nullopt;
        }
    }
    return vars;
}

}  // namespace roomwise::gateway
