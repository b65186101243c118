// --set overrides: each "KEY=VALUE" parsed as TOML (or taken as a bare string) and put
// into the case tree, creating tables on the way; values remember the argument as origin.
#include "io/case_overrides.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace whirl::case_io {

namespace {

using Reporter = std::function<void(const std::string&)>;

std::optional<std::size_t> as_index(std::string_view segment) {
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  if (segment.empty() || ec != std::errc() || end != segment.data() + segment.size()) {
    return std::nullopt;
  }
  return index;
}

// KEY's dotted parts; nullopt after reporting a key without parts.
std::optional<std::vector<std::string>> key_segments(const std::string& argument, std::size_t eq,
                                                     const Reporter& fail) {
  std::vector<std::string> segments;
  for (std::size_t start = 0;;) {
    const auto dot = argument.find('.', start);
    const auto end = std::min(dot, eq);
    segments.push_back(argument.substr(start, end - start));
    if (dot >= eq) break;
    start = dot + 1;
  }
  for (const auto& s : segments) {
    if (s.empty()) {
      fail(fmt::format("key '{}' has an empty part", argument.substr(0, eq)));
      return std::nullopt;
    }
  }
  return segments;
}

// VALUE as TOML, in a table under "v"; anything that is not TOML and does not look like an
// attempt at an array, table or quoted string is a bare string ("reynolds", "7.5 mm").
std::optional<toml::table> parse_value(std::string value_text, const std::string& origin,
                                       const Reporter& fail) {
  const auto first = value_text.find_first_not_of(" \t");
  value_text = first == std::string::npos ? "" : value_text.substr(first);
  try {
    return toml::parse("v = " + value_text, origin);
  } catch (const toml::parse_error& e) {
    if (value_text.empty() ||
        std::string_view("[{\"'").find(value_text.front()) != std::string_view::npos) {
      fail(fmt::format("VALUE is not a TOML value: {}", e.description()));
      return std::nullopt;
    }
    toml::table parsed;
    parsed.insert("v", value_text);
    return parsed;
  }
}

// Puts value at the key path, creating missing tables; the new nodes get origin.
void place(toml::table& root, const std::vector<std::string>& segments, toml::node&& value,
           const std::string& origin, Context& ctx, const Reporter& fail) {
  toml::node* current = &root;
  std::string walked;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& seg = segments[i];
    const bool last = i + 1 == segments.size();
    const std::string here = walked.empty() ? seg : walked + "." + seg;
    if (auto* table = current->as_table()) {
      if (last) {
        const auto [it, inserted] = table->insert_or_assign(seg, std::move(value));
        (void)inserted;
        if (it->second.source().begin.line == 0) ctx.set_origin(it->second, origin);
        return;
      }
      toml::node* child = table->get(seg);
      if (child == nullptr) {
        // A new table (e.g. a profile on a film that had none).
        auto [it, inserted] = table->insert(seg, toml::table{});
        (void)inserted;
        child = &it->second;
        ctx.set_origin(*child, origin);
      }
      current = child;
    } else if (auto* array = current->as_array()) {
      const auto index = as_index(seg);
      if (!index || *index >= array->size()) {
        fail(
            fmt::format("'{}' is an array of {} element(s); expected an index 0..{} in place "
                        "of '{}'",
                        walked, array->size(), array->size() == 0 ? 0 : array->size() - 1, seg));
        return;
      }
      if (last) {
        auto it =
            array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index), std::move(value));
        if (it->source().begin.line == 0) ctx.set_origin(*it, origin);
        return;
      }
      current = array->get(*index);
    } else {
      fail(fmt::format("'{}' is a value ({}), not a table or array; cannot set '{}'", walked,
                       show(*current), here));
      return;
    }
    walked = here;
  }
}

}  // namespace

void apply_override(toml::table& root, const std::string& argument, Context& ctx) {
  const std::string origin = std::string(kSetPrefix) + argument;
  const Reporter fail = [&](const std::string& text) { ctx.add(origin + ": " + text); };
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail("expected KEY=VALUE, e.g. --set bearings.0.film.grid=[48,12]");
    return;
  }
  const auto segments = key_segments(argument, eq, fail);
  if (!segments) return;
  auto parsed = parse_value(argument.substr(eq + 1), origin, fail);
  if (!parsed) return;
  place(root, *segments, std::move(*parsed->get("v")), origin, ctx, fail);
}

}  // namespace whirl::case_io
