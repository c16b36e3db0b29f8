#include "predict_eval/door_trace.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/strings/strip.h"

namespace roomwise::tools {

std::optional<bool> DoorTrace::state_at(domain::Timestamp t) const {
    auto it = std::upper_bound(rows.begin(), rows.end(), t,
                               [](domain::Timestamp v, const TraceRow& r) { return v < r.at; });
    if (it == rows.begin()) return std::nullopt;
    return std::prev(it)->open;
}

absl::StatusOr<std::vector<DoorTrace>> parse_trace(const std::string& text,
                                                   const std::string& source, domain::DoorId door,
                                                   long offset_s) {
    std::map<domain::DoorId, DoorTrace> doors;
    std::istringstream in(text);
    std::string line;
    int line_no = 0;
    auto bad = [&](absl::string_view why) {
        return absl::InvalidArgumentError(
            absl::StrCat(source, ":", line_no, ": ", why, ": '", line, "'"));
    };
    while (std::getline(in, line)) {
        ++line_no;
        const absl::string_view l = absl::StripAsciiWhitespace(line);
        if (l.empty() || l.front() == '#') continue;
        long long t_s = 0;
        int state = -1;
        domain::DoorId id = door;
        if (l.find(',') != absl::string_view::npos) {
            if (std::isalpha(static_cast<unsigned char>(l.front())) != 0) continue;  // header
            std::vector<absl::string_view> f = absl::StrSplit(l, ',');
            if (f.size() != 3) return bad("want door_id,timestamp,open");
            if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(f[0]), &id)) return bad("bad door_id");
            if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(f[1]), &t_s))
                return bad("bad timestamp");
            if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(f[2]), &state)) return bad("bad open");
        } else {
            std::vector<absl::string_view> f =
                absl::StrSplit(l, absl::ByAnyChar(" \t"), absl::SkipEmpty());
            if (f.size() != 2) return bad("want '<unix seconds> <0|1>'");
            if (!absl::SimpleAtoi(f[0], &t_s)) return bad("bad seconds");
            if (!absl::SimpleAtoi(f[1], &state)) return bad("bad state");
        }
        if (state != 0 && state != 1) return bad("state must be 0 or 1");
        auto& d = doors[id];
        d.door = id;
        d.rows.push_back({domain::Timestamp{} + std::chrono::seconds(t_s + offset_s), state == 1});
    }
    std::vector<DoorTrace> out;
    for (auto& [_, d] : doors) {
        std::stable_sort(d.rows.begin(), d.rows.end(),
                         [](const TraceRow& a, const TraceRow& b) { return a.at < b.at; });
        out.push_back(std::move(d));
    }
    if (out.empty()) {
        return absl::InvalidArgumentError(absl::StrCat(source, ": no door states in the file"));
    }
    return out;
}

}  // namespace roomwise::tools
